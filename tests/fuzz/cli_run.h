// Runs the switchopt binary on one fuzz case with a deadline and sorts the outcome: exit code, stderr
// lines, timeout (a hang) or a signal (a crash).
#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace switchopt::fuzz {

struct CliOutcome {
  int exit_code = -1;   // the binary's exit code; 124 timeout, 128 + n killed by signal n
  int stderr_lines = 0;
  std::string err;      // stderr, for failure messages
  bool timed_out() const { return exit_code == 124 || exit_code == 137; }
  bool crashed() const { return exit_code > 128 && !timed_out(); }
};

inline std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// `args` is appended verbatim to the binary. stdin is closed, so a prompt fails instead of waiting.
inline CliOutcome RunCli(const std::string& binary, const std::string& args, const std::string& data_dir,
                         int timeout_s, const std::string& scratch) {
  const std::string err_path = scratch + "/stderr.txt";
  const std::string cmd = "SWITCHOPT_DATA_DIR=" + ShellQuote(data_dir) + " timeout -k 5 " + std::to_string(timeout_s) +
                          " " + ShellQuote(binary) + " " + args + " </dev/null >/dev/null 2>" + ShellQuote(err_path);
  const int status = std::system(cmd.c_str());
  CliOutcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  std::ifstream in(err_path);
  std::stringstream ss;
  ss << in.rdbuf();
  o.err = ss.str();
  o.stderr_lines = static_cast<int>(std::count(o.err.begin(), o.err.end(), '\n'));
  return o;
}

}  // namespace switchopt::fuzz
