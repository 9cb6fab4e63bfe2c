// The tuning-flag table (tools/cli/tuning_flag.h) drives parsing, help and the bench fingerprint: every
// entry must parse into its own field, show its default, and change the fingerprint; the fingerprint
// must stay the one older bench folders recorded.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tools/cli/trial_flags.h"

namespace switchopt {
namespace {

Flags MakeFlags(std::vector<std::string> args) {
  args.insert(args.begin(), "switchopt");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return Flags(static_cast<int>(argv.size()), argv.data(), 1);
}

const std::set<std::string> kBenchTuning = {"execute"};

// Options that differ from the defaults in `flag` alone: the range's end away from the default, the
// first other choice, the other switch position.
TrialOptions WithOtherValue(const TuningFlag& flag) {
  TrialOptions o;
  if (auto* v = std::get_if<IntField>(&flag.value)) v->field(o) = static_cast<int>(v->field(o) != v->lo ? v->lo : v->hi);
  if (auto* v = std::get_if<SeedField>(&flag.value)) v->field(o) = v->field(o) != uint64_t(v->lo) ? v->lo : v->hi;
  if (auto* v = std::get_if<RealField>(&flag.value)) v->field(o) = v->field(o) != v->lo ? v->lo : v->hi;
  if (auto* v = std::get_if<SwitchField>(&flag.value)) v->field(o) = !v->field(o);
  if (auto* v = std::get_if<TextField>(&flag.value)) {
    const std::string choices = std::string(flag.metavar) + "|";
    for (size_t start = 0, bar; (bar = choices.find('|', start)) != std::string::npos; start = bar + 1)
      if (choices.substr(start, bar - start) != v->field(o)) {
        v->field(o) = choices.substr(start, bar - start);
        break;
      }
  }
  return o;
}

TEST(TrialFlags, DefaultFingerprintIsEmpty) {
  // Captured from switchopt 62430cf: a folder benched with the defaults records "tuning": "".
  EXPECT_EQ(GivenTuningFlags(MakeFlags({}), kBenchTuning, false), "");
  EXPECT_EQ(GivenTuningFlags(MakeFlags({"--out", "d", "--one", "10/004_sugar_box/single/0", "--scenes", "10"}),
                             kBenchTuning, false),
            "");
}

TEST(TrialFlags, FingerprintIsTheOneOlderFoldersRecorded) {
  // Captured from switchopt 62430cf's "this run: '...'" mismatch message for exactly these flags.
  const Flags f = MakeFlags({"--out", "d", "--one", "10/004_sugar_box/single/0", "--w-velocity", "1.0", "--threads",
                             "3", "--arm", "left", "--execute", "--stop-when-settled", "0", "--subproblem-line-search",
                             "cubic", "--ompl-time", "2e0"});
  EXPECT_EQ(GivenTuningFlags(f, kBenchTuning, false),
            "--arm left --execute --ompl-time 2e0 --stop-when-settled 0 --subproblem-line-search cubic --w-velocity 1.0");
  EXPECT_EQ(GivenTuningFlags(f, kBenchTuning, true),
            "--arm left --execute --ompl-time 2e0 --stop-when-settled 0 --subproblem-line-search cubic --threads 3 "
            "--w-velocity 1.0");
}

TEST(TrialFlags, EveryFlagParsesIntoItsOwnFieldAndChangesTheFingerprint) {
  const TrialOptions defaults;
  for (const TuningFlag& flag : TuningFlagTable()) {
    SCOPED_TRACE(flag.name);
    const TrialOptions wanted = WithOtherValue(flag);
    const std::string text = TuningFlagValue(flag, wanted);
    ASSERT_NE(text, TuningFlagValue(flag, defaults));
    Flags f = MakeFlags({std::string("--") + flag.name, text});
    TrialOptions parsed;
    ReadTuningFlag(f, flag, &parsed);
    EXPECT_NO_THROW(f.Finish());
    EXPECT_EQ(TuningFlagValue(flag, parsed), text);
    for (const TuningFlag& other : TuningFlagTable()) {  // two entries on one field would show here
      if (&other != &flag) {
        EXPECT_EQ(TuningFlagValue(other, parsed), TuningFlagValue(other, defaults)) << other.name;
      }
    }
    const std::string given = std::string("--") + flag.name + " " + text;
    EXPECT_EQ(GivenTuningFlags(f, kBenchTuning, true), given);
    EXPECT_EQ(GivenTuningFlags(f, kBenchTuning, false), flag.changes_results ? given : "");
  }
}

TEST(TrialFlags, FlagNamesAreUnique) {
  std::set<std::string> names;
  for (const TuningFlag& flag : TuningFlagTable()) EXPECT_TRUE(names.insert(flag.name).second) << flag.name;
}

TEST(TrialFlags, NumbersOutOfRangeOrNotFiniteAreOneLineUsageErrors) {
  for (const TuningFlag& flag : TuningFlagTable()) {
    if (std::holds_alternative<TextField>(flag.value)) continue;
    SCOPED_TRACE(flag.name);
    for (const std::string bad : {"nan", "1e400", "x", "2000000000000000000000"}) {
      Flags f = MakeFlags({std::string("--") + flag.name, bad});
      TrialOptions o;
      try {
        ReadTuningFlag(f, flag, &o);
        ADD_FAILURE() << bad << " was accepted";
      } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find(std::string("--") + flag.name), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      }
    }
  }
}

TEST(TrialFlags, HelpListsEveryFlagWithItsDefault) {
  const std::string help = TrialTuningFlagsHelp();
  const TrialOptions defaults;
  for (const TuningFlag& flag : TuningFlagTable()) {
    const std::string line_start = std::string("--") + flag.name + " " + flag.metavar;
    const size_t at = help.find(line_start);
    ASSERT_NE(at, std::string::npos) << flag.name;
    const std::string line = help.substr(at, help.find('\n', at) - at);
    EXPECT_NE(line.find(flag.help), std::string::npos) << line;
    EXPECT_NE(line.find("[" + TuningFlagValue(flag, defaults) + "]"), std::string::npos) << line;
  }
}

}  // namespace
}  // namespace switchopt
