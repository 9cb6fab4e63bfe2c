// One attempt of a `switchopt sequence` folder as its results line records it (protocol "sequence"): which
// object of which sequence, and SceneReplica's outcome columns for it. Read by results_file (a line is a
// complete record when it parses) and by the sequence report.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace switchopt {

struct SequenceAttempt {
  std::string sequence, scene, order, method, object, failure;
  int position = 0;
  bool present = false, planned = false, grasped = false, placed = false;
  double planning_time_ms = -1;  // < 0: nothing was planned (the object had left the table)
  int disturbed = 0;             // other objects moved > 2 cm or tipped by this attempt
};

// One results line of a sequence folder as an attempt; throws nlohmann::json::exception naming the first
// missing or mistyped field.
SequenceAttempt SequenceAttemptFromJson(const nlohmann::json& j);

}  // namespace switchopt
