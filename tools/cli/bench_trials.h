// The trials of a benchmark: every (scene, object, method, trial index) is one independent trial, named by
// a key "scene/object/method/seed". The seed is seed0 + trial index, so every method of a trial index
// sees the same seed and therefore the same initial target (RunTrial's CandidateOrder).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace switchopt {

struct BenchTrial {
  std::string scene;        // a shipped scene id ("10") or a scene file's name ("my_table.xml")
  std::string object, method;
  uint64_t seed = 0;
  std::string Key() const;  // "10/035_power_drill/switchopt/3", "my_table.xml/035_power_drill/switchopt/3"
};

// Parses a key, with '/' or whitespace as the separator ("10 035_power_drill switchopt 3" also works).
// Throws UsageError naming the text for anything else. Does not check that scene/object/method exist.
BenchTrial ParseTrialKey(const std::string& text);

struct BenchGrid {
  std::vector<std::string> scenes;  // labels, as BenchTrial::scene
  std::vector<std::vector<std::string>> objects;  // per scene, in scene-file order
  std::vector<std::string> methods;
  int trials = 0;
  uint64_t seed0 = 0;
};

// In the order scene, object, trial index, method: an interrupted run then holds whole trial indices of
// all methods rather than all trials of one method.
std::vector<BenchTrial> ExpandTrials(const BenchGrid& grid);

}  // namespace switchopt
