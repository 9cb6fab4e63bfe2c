// The switchopt binary on bad input: one line on stderr, exit code 2 (1 for a valid request that cannot be
// served, e.g. an object with no reachable grasp), never a crash, a hang or a stdin prompt.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

namespace {

struct CommandRun {
  int exit_code;
  std::string err;
};

// Runs the binary with stdin closed (a prompt would fail instead of hanging) and captures stderr.
CommandRun RunSwitchopt(const std::string& args) {
  const std::string cmd = std::string("timeout 60 ") + SWITCHOPT_BINARY + " " + args + " 2>&1 >/dev/null </dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::string err;
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), p)) err += buf.data();
  const int status = pclose(p);
  return {WEXITSTATUS(status), err};
}

int Lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

void ExpectUsageError(const std::string& args, const std::string& needle) {
  const CommandRun r = RunSwitchopt(args);
  EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
  EXPECT_EQ(Lines(r.err), 1) << args << ": " << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << args << ": " << r.err;
}

TEST(Cli, BadInputIsOneLineAndExitTwo) {
  ExpectUsageError("nonsense", "unknown command");
  ExpectUsageError("trial --scene 11", "unknown scene 11");
  ExpectUsageError("trial --object 999_unicorn --no-execute", "unknown object '999_unicorn'");
  ExpectUsageError("trial --method fastest", "unknown method");
  ExpectUsageError("trial --seed -3", "--seed");
  ExpectUsageError("trial --epsilon-explore nan", "not a finite number");
  ExpectUsageError("trial --epsilon-explore 2", "--epsilon-explore");
  ExpectUsageError("trial --bogus 1", "unknown flag --bogus");
  ExpectUsageError("trial --render --no-execute", "--render");
  ExpectUsageError("fk --joints 0,0,0", "8 comma-separated values");
  ExpectUsageError("fk --joints 0,0,0,0,0,0,0,abc", "not a finite number");
  ExpectUsageError("fk --joints 0,0,0,0,0,0,0,0 --frame nowhere", "unknown frame");
  ExpectUsageError("render", "--result");
  ExpectUsageError("render --result /nonexistent/result.json", "cannot read");
}

TEST(Cli, ObjectWithoutReachableGraspIsOneLineExitOne) {
  // Scene 10's sugar box lies on the robot's left, out of the right arm's reach.
  const CommandRun r =
      RunSwitchopt("trial --scene 10 --object 004_sugar_box --arm right --no-execute --out /tmp/switchopt_cli_test");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("no reachable grasp"), std::string::npos) << r.err;
}

TEST(Cli, FkPrintsThePublishedHomePose) {
  const std::string cmd = std::string(SWITCHOPT_BINARY) + " fk --joints 0.15,-1.1,1.4679,2.714,1.7095,-1.5708,1.37,0";
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 1024> buf{};
  std::string out;
  while (fgets(buf.data(), buf.size(), p)) out += buf.data();
  EXPECT_EQ(WEXITSTATUS(pclose(p)), 0);
  EXPECT_NE(out.find("\"position\":[0.176"), std::string::npos) << out;
}

}  // namespace
