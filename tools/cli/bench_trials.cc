#include "tools/cli/bench_trials.h"

#include <sstream>

#include "tools/cli/flags.h"

namespace switchopt {

std::string BenchTrial::Key() const {
  return scene + "/" + object + "/" + method + "/" + std::to_string(seed);
}

BenchTrial ParseTrialKey(const std::string& text) {
  std::string spaced = text;
  for (char& c : spaced)
    if (c == '/') c = ' ';
  std::istringstream in(spaced);
  std::vector<std::string> parts;
  for (std::string p; in >> p;) parts.push_back(p);
  if (parts.size() != 4)
    throw UsageError("--one needs 'scene/object/method/seed' (or 'scene object method seed'), got '" + text + "'");
  BenchTrial t;
  const long seed = ParseInt(parts[3], "--one seed");
  if (seed < 0) throw UsageError("--one seed must be >= 0, got '" + text + "'");
  t.scene = parts[0];
  t.object = parts[1];
  t.method = parts[2];
  t.seed = static_cast<uint64_t>(seed);
  return t;
}

std::vector<BenchTrial> ExpandTrials(const BenchGrid& grid) {
  std::vector<BenchTrial> out;
  for (size_t s = 0; s < grid.scenes.size(); ++s)
    for (const std::string& object : grid.objects[s])
      for (int i = 0; i < grid.trials; ++i)
        for (const std::string& method : grid.methods)
          out.push_back({grid.scenes[s], object, method, grid.seed0 + static_cast<uint64_t>(i)});
  return out;
}

}  // namespace switchopt
