// Flags: the command line of one subcommand, "--name value" or "--name" (boolean), parsed strictly.
//
// Every getter marks its flag as used; Finish() rejects flags no getter asked for, so a typo is an error
// rather than a silently ignored option. Malformed values (not a number, NaN, out of range) throw
// UsageError with a one-line message naming the flag.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace switchopt {

struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

class Flags {
 public:
  // Parses argv[first..argc). Positional arguments (not starting with "--") are kept in order.
  Flags(int argc, char** argv, int first);

  std::string String(const std::string& name, const std::string& fallback);
  std::optional<std::string> OptionalString(const std::string& name);
  long Int(const std::string& name, long fallback, long min_value, long max_value);
  double Double(const std::string& name, double fallback, double min_value, double max_value);
  bool Bool(const std::string& name);  // present without a value => true
  std::vector<double> DoubleList(const std::string& name);  // comma-separated; empty if absent
  std::vector<std::string> StringList(const std::string& name, const std::vector<std::string>& fallback);
  // Commands that take positional arguments read them here; Finish() rejects them for all others.
  const std::vector<std::string>& positional() const {
    positional_taken_ = true;
    return positional_;
  }
  // Every "--name [value]" as given, by name; does not mark anything used. `switchopt bench` forwards its
  // tuning flags verbatim into the per-trial command lines it lists.
  const std::map<std::string, std::optional<std::string>>& given() const { return values_; }

  // Throws UsageError naming the first flag that no getter consumed, or a positional argument nobody read.
  void Finish() const;

 private:
  std::optional<std::string> Take(const std::string& name);

  std::map<std::string, std::optional<std::string>> values_;
  std::set<std::string> used_;
  std::vector<std::string> positional_;
  mutable bool positional_taken_ = false;
};

// Strict number parsing used by Flags (and by anything else that reads numbers from text).
double ParseDouble(const std::string& text, const std::string& what);
long ParseInt(const std::string& text, const std::string& what);

}  // namespace switchopt
