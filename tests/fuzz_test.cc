// Fuzz: mutated scene, URDF, grasp-set, result.json and results.jsonl files (tests/fuzz/fuzz_run.h) through
// the switchopt binary and the parsers. Every case must give a documented exit code with exactly one
// stderr line on failure, and nothing may hang or crash. tests/bench/fuzz_bench runs more cases.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "tests/fuzz/fuzz_run.h"

namespace switchopt {
namespace {

TEST(FuzzTest, MutatedInputFilesGiveDocumentedExitCodesAndOneLine) {
  fuzz::FuzzSettings s;
  s.binary = SWITCHOPT_BINARY;
  s.source_dir = SWITCHOPT_DATA_DIR;  // the shipped data, whatever the environment says
  s.scratch = "/tmp/switchopt_fuzz_test_" + std::to_string(getpid());
  s.cases_per_file = FUZZ_CASES_PER_FILE;
  s.seed = 12;
  std::filesystem::remove_all(s.scratch);
  std::filesystem::create_directories(s.scratch);
  const fuzz::FuzzTally t = fuzz::RunFuzz(s);
  std::filesystem::remove_all(s.scratch);

  EXPECT_EQ(t.cases, 5 * FUZZ_CASES_PER_FILE);
  for (size_t i = 0; i < t.failures.size() && i < 20; ++i) ADD_FAILURE() << t.failures[i];
  EXPECT_EQ(t.failures.size(), 0u);
  EXPECT_EQ(t.hangs, 0);
  EXPECT_EQ(t.crashes, 0);
  // The mutations must actually reach the refusal paths, or this test could not fail.
  for (const char* kind : {"scene", "urdf", "results.jsonl", "result.json"})
    EXPECT_GT(t.exit_codes.at(kind).count(2) ? t.exit_codes.at(kind).at(2) : 0, FUZZ_CASES_PER_FILE / 10) << kind;
  EXPECT_GT(t.exit_codes.at("scene").count(0) ? t.exit_codes.at("scene").at(0) : 0, 0) << "some mutations are harmless";
}

}  // namespace
}  // namespace switchopt
