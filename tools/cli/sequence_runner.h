// SceneReplica's sequential pick-and-place protocol (shared facts scenereplica_all20.md §3) as a benchmark:
// per scene and order, the objects are picked one after another. Each attempt plans with the chosen method
// through RunArmTrial (planner/trial/arm_trial.h, exactly what `switchopt trial` runs) in the scene as the
// earlier attempts left it, executes a planned success in MuJoCo physics (sim/pick_and_place.h: approach,
// close, lift 0.25 m, carry to x = 0.78, shoulder swing, release), and writes the scene anew for the next
// attempt (sim/settled_scene.h): every object at the pose physics left it in, the objects no longer on the
// table top removed (the one placed at the drop-off, and any pushed off the table).
//
// After a failed attempt SceneReplica's bench scripts (bench_model_based_grasping*.py) open the gripper,
// stow the arm and go on to the next object of the order: every object is attempted once, and a failed
// one stays where it ended up (its pose is read again for the next planning scene). So does this runner:
// a failed object that is still on the table stays there as an obstacle; one that fell off is gone.
//
// Records: one line per attempt in DIR/results.jsonl (tools/cli/results_file.h), keyed
// "<scene>/<order>/<method>/<arm>/<seed>/<position>". The scene each attempt planned in and the one it
// left are files under DIR/scenes/<sequence>/ ("before_<position>.xml"; position 1 plans in the scene file
// itself), named with their hashes in the line. Resuming: a rerun continues every unfinished sequence
// after its last recorded attempt, from the scene file that attempt left (identical to an uninterrupted
// run: each attempt reloads its World from that file either way), so an interrupted sequence loses no
// finished attempt and finished sequences are skipped.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

#include "planner/trial_data/trial_options.h"
#include "sim/pick_and_place.h"
#include "tools/cli/bench_inputs.h"
#include "tools/cli/experiment_id.h"
#include "tools/cli/results_file.h"

namespace switchopt {

struct SequenceSpec {
  std::string scene;   // a shipped id ("10") or a scene file's name (BenchInputs label)
  std::string order;   // nearest_first | random (tools/cli/sequence_orders.h)
  std::string method;  // any of MethodNames()
  std::string arm = "both";
  uint64_t seed = 0;   // every attempt's trial seed
  std::string Key() const;  // "10/nearest_first/switchopt/both/0"
};

// Parses a key of Key()'s form; UsageError naming the text otherwise (does not check that the parts exist).
SequenceSpec ParseSequenceKey(const std::string& text);

struct SequenceSettings {
  TrialOptions base;          // tuning of every attempt's trial (scene, object, method, arm, seed set per attempt),
                              // base.pick_and_place the physics of an attempt
  double disturb_distance_m = 0.02;  // another object moved farther than this (m) by an attempt is disturbed
  double tip_angle_deg = 20;         // ... or its up axis turned by more than this (deg): tipped
  ExperimentId id;            // stamped into every line
  BenchInputs inputs;         // the scene files besides the shipped scenes
  std::string Validate() const;  // "" if valid, else a one-line reason
};

// The objects of a sequence's scene in its order.
std::vector<std::string> SequenceObjects(const SequenceSpec& spec, const SequenceSettings& settings);

// Runs the attempts of `spec` that `recorded` (attempt lines of this sequence already in the folder, by
// position) does not hold, in order, appending one line each through `writer`; returns how many it ran.
// Throws std::runtime_error when the scene file a recorded attempt left is missing or changed.
int RunSequence(const SequenceSpec& spec, const SequenceSettings& settings, const std::string& dir,
                const std::map<int, nlohmann::json>& recorded, ResultsWriter& writer);

}  // namespace switchopt
