#include "tools/cli/flags.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace switchopt {

Flags::Flags(int argc, char** argv, int first) {
  for (int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) {
      positional_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::optional<std::string> value;
    const size_t eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    } else if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0) {
      value = argv[++i];
    }
    if (name.empty()) throw UsageError("empty flag name '--'");
    if (values_.count(name)) throw UsageError("flag --" + name + " given twice");
    values_[name] = value;
  }
}

std::optional<std::string> Flags::Take(const std::string& name) {
  used_.insert(name);
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  if (!it->second) throw UsageError("flag --" + name + " needs a value");
  return it->second;
}

std::string Flags::String(const std::string& name, const std::string& fallback) {
  return OptionalString(name).value_or(fallback);
}

std::optional<std::string> Flags::OptionalString(const std::string& name) { return Take(name); }

long Flags::Int(const std::string& name, long fallback, long min_value, long max_value) {
  const auto text = Take(name);
  if (!text) return fallback;
  const long v = ParseInt(*text, "--" + name);
  if (v < min_value || v > max_value)
    throw UsageError("--" + name + " must be in [" + std::to_string(min_value) + ", " + std::to_string(max_value) +
                     "], got " + *text);
  return v;
}

double Flags::Double(const std::string& name, double fallback, double min_value, double max_value) {
  const auto text = Take(name);
  if (!text) return fallback;
  const double v = ParseDouble(*text, "--" + name);
  if (v < min_value || v > max_value) {
    std::ostringstream s;
    s << "--" << name << " must be in [" << min_value << ", " << max_value << "], got " << *text;
    throw UsageError(s.str());
  }
  return v;
}

bool Flags::Bool(const std::string& name) {
  used_.insert(name);
  auto it = values_.find(name);
  if (it == values_.end()) return false;
  if (!it->second) return true;
  if (*it->second == "true" || *it->second == "1") return true;
  if (*it->second == "false" || *it->second == "0") return false;
  throw UsageError("flag --" + name + " takes no value (or true/false), got '" + *it->second + "'");
}

std::vector<std::string> Flags::StringList(const std::string& name, const std::vector<std::string>& fallback) {
  const auto text = Take(name);
  if (!text) return fallback;
  std::vector<std::string> out;
  if (text->empty() || text->front() == ',' || text->back() == ',')
    throw UsageError("--" + name + " has an empty list item in '" + *text + "'");
  std::stringstream ss(*text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) throw UsageError("--" + name + " has an empty list item in '" + *text + "'");
    out.push_back(item);
  }
  if (out.empty()) throw UsageError("--" + name + " needs a comma-separated list");
  return out;
}

std::vector<double> Flags::DoubleList(const std::string& name) {
  std::vector<double> out;
  for (const std::string& item : StringList(name, {})) out.push_back(ParseDouble(item, "--" + name));
  return out;
}

void Flags::Finish() const {
  for (const auto& [name, value] : values_)
    if (!used_.count(name)) throw UsageError("unknown flag --" + name);
  if (!positional_taken_ && !positional_.empty())
    throw UsageError("unexpected argument '" + positional_.front() + "' (flags are --name value)");
}

double ParseDouble(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
    throw UsageError(what + ": '" + text + "' is not a finite number");
  return v;
}

long ParseInt(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    throw UsageError(what + ": '" + text + "' is not an integer");
  return v;
}

}  // namespace switchopt
