// fuzz_bench: the fuzz run of tests/fuzz_test.cc with more cases, result.json mutations that parse also
// rendered, and a summary instead of assertions (like the other benchmark programs, it reports and
// never fails a build). Usage: fuzz_bench [cases per file (300)] [seed (1)]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "tests/fuzz/fuzz_run.h"

int main(int argc, char** argv) {
  using namespace switchopt;
  fuzz::FuzzSettings s;
  s.binary = SWITCHOPT_BINARY;
  s.source_dir = SWITCHOPT_DATA_DIR;
  s.scratch = "/tmp/switchopt_fuzz_bench_" + std::to_string(getpid());
  s.cases_per_file = argc > 1 ? std::atoi(argv[1]) : 300;
  s.seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  s.timeout_s = 60;
  s.render_accepted_results = true;
  std::filesystem::remove_all(s.scratch);
  std::filesystem::create_directories(s.scratch);
  const auto start = std::chrono::steady_clock::now();
  const fuzz::FuzzTally t = fuzz::RunFuzz(s);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::filesystem::remove_all(s.scratch);

  std::printf("%d cases (%d CLI runs, %d in-process parses) in %.0f s: %d passed, %zu failed "
              "(%d hangs, %d crashes, %d wrong exit codes, %d wrong stderr line counts)\n",
              t.cases, t.cli_runs, t.in_process, seconds, t.passed, t.failures.size(), t.hangs, t.crashes,
              t.wrong_exit, t.wrong_lines);
  for (const auto& [kind, codes] : t.exit_codes) {
    std::printf("  %-14s", kind.c_str());
    for (const auto& [code, n] : codes) std::printf("  exit %d: %d", code, n);
    std::printf("\n");
  }
  for (const std::string& f : t.failures) std::printf("  FAIL %s\n", f.c_str());
  return 0;
}
