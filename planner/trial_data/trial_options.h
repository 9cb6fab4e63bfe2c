// TrialOptions: one trial = (scene, object, method, seed) plus every solver setting, each with one home.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/grasp/grasp_generator.h"
#include "planner/grasp/grasp_ik.h"
#include "planner/trial_data/ompl_options.h"
#include "planner/trajopt/problem_options.h"
#include "planner/trajopt/sqp_solver.h"
#include "planner/trial_data/switchopt_options.h"
#include "sim/pick_and_place.h"

namespace switchopt {

// The methods of paper §III-C, then the OMPL peers (planner/ompl/ompl_strategy.h).
const std::vector<std::string>& MethodNames();  // single, multi, switchopt, switchopt-noexplore, switchopt-fullseed, ompl, ompl-sequential, ompl-optimal
std::string MethodList();                       // the names above, comma-separated (error messages)

// TrialOptions::scene of a trial whose scene is a file (TrialOptions::scene_file), not a shipped id.
inline constexpr int kSceneFromFile = -1;

struct TrialOptions {
  int scene = 10;                // a shipped scene id (scenes/scene_<id>.xml), or kSceneFromFile
  // The user's own MJCF scene (scenes/README.md conventions); "" = the shipped scene `scene`. When set,
  // `scene` is kSceneFromFile and results name the scene by the file's name and content hash.
  std::string scene_file;
  // A grasp-set JSON file (planner/grasp/grasp_io.h) for `object`, used instead of generating candidates;
  // "" = generate. Its poses are taken in the object frame and placed at the scene's object pose.
  std::string grasp_file;
  std::string object = "035_power_drill";
  std::string method = "switchopt";
  // Arms to plan with: "right", "left" or "both" (the arm rule below decides which arms run, and which
  // answer is kept).
  std::string arm = "both";
  // How a trial with both arms spends its time (planner/trial/arm_trial.h), the same for every method:
  // "ranked" = the arms in the order of the median shoulder-to-grasp distance, the second one's answer
  // used only when the first's is not enough (below); "all" = every arm runs to its end, the better kept.
  std::string arm_rule = "ranked";
  // "ranked": the first arm's answer is enough, so the second is not needed, when it is a success with a
  // best merit at most this. success_merit (or more) = any success; 0 = the second arm always runs.
  // 0.005 (a sixth of success_merit): of the bars measured in README "Both arms" the one that keeps
  // SwitchOpt's median best merit within ~5 % of planning both arms (0.0075: 11-26 % worse) for 0.8-0.9x time.
  double arm_enough_merit = 0.005;
  uint64_t seed = 0;
  int grasps = 300;              // K: candidates per object (paper: 300)
  double standoff_m = kDefaultStandoffM;  // m back along each grasp's approach axis: the standoff waypoint's pose
  uint64_t grasp_seed = 0;       // the grasp set is fixed per object (like the paper's precomputed set)
  int threads = 0;               // candidate evaluation and IK prefetch; 0 = all cores
  double success_merit = 0.03;   // paper §III-D
  // Path repair (a project addition, the same for every method): while the answer's straight segments
  // collide between the constrained samples, add the first and the deepest colliding configuration of
  // every colliding segment as constraint samples and optimize on from the answer, at most this many times.
  int repair_rounds = 10;       // 5 left 3 of 140 SwitchOpt answers colliding that 6-7 rounds cleared
  ProblemOptions problem;
  SqpOptions sqp;
  IkOptions ik;
  SwitchOptOptions switchopt;
  OmplOptions ompl;              // the OMPL peers (--method ompl, ompl-sequential, ompl-optimal) only
  // The physics of a `switchopt sequence` attempt (grasp, lift, carry, release); trial and bench execute
  // with ExecuteGrasp's defaults and do not read it.
  PickAndPlaceOptions pick_and_place;
  std::string Validate() const;  // "" if valid, else a one-line reason
  int ResolvedThreads() const;   // threads, or the hardware's thread count for 0
};

}  // namespace switchopt
