// How many repetitions (seeds, trials, random cases) a test runs in this build. CI's sanitizer pass
// (.ci/run: ASan + UBSan at -O1, SWITCHOPT_SANITIZER_BUILD defined by tests/CMakeLists.txt) looks for
// memory errors and undefined behaviour on the code paths a test drives, not for statistics, and each
// repetition costs ~20-60x its Release time there: a test that repeats one code path over several seeds
// runs fewer of them in that pass. Never use it to skip a code path; the Release pass runs them all.
#pragma once

namespace switchopt::testing {

#ifdef SWITCHOPT_SANITIZER_BUILD
inline constexpr bool kSanitizerPass = true;
#else
inline constexpr bool kSanitizerPass = false;
#endif

// `release` repetitions in the README's test command, `sanitizer` (fewer) in CI's sanitizer pass.
constexpr int Repetitions(int release, int sanitizer) { return kSanitizerPass ? sanitizer : release; }

}  // namespace switchopt::testing
