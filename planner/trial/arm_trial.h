// Dual-arm trials: the paper's future work ("running optimization threads in parallel and retaining the
// best arm-object solution"). A trial with options.arm == "both" plans on one grasp set for both arms
// (the grippers are identical and the set is generated with the right one's model whichever arm asks,
// so it does not depend on the arm: `--arm left` alone plans exactly as the left arm inside `--arm
// both`), each arm with its own per-trial IK cache, SQP solver and seeded candidate order (the same
// order for every method, as the paper's protocol requires: the initial target of an arm is its first
// reachable candidate of that order).
//
// The arm rule (TrialOptions::arm_rule), one for every method, decided before any planning and never by
// timing, so the answer is the same with any number of threads:
//   "ranked" (the default): the arms are ranked by the median distance from the arm's shoulder (at the
//     start configuration) to the candidates' grasp positions, nearer first, the right arm on a tie: a
//     geometric guess that needs no IK and no planning. The first arm plans; the second arm's answer is
//     used only when the first's is not enough: not a success with a best merit of at most
//     TrialOptions::arm_enough_merit (a failure, no reachable grasp, an exception, or a success above
//     that merit). The answer is the first arm's when it was enough, else the better of both (below).
//     With one thread the second arm starts only then, and so it does with more for a method whose own
//     work spreads over threads (Multi-Goal: Strategy::SpreadsOverThreads), each arm with all of them.
//     Otherwise, with two or more threads, both arms start at once, each on half of them, and the
//     second one is stopped (at its next IK lookup of the initial target, SQP step, switch or recorded
//     answer: TrialRecorder) as soon as the first's is enough.
//   "all": every arm runs to its end and the better answer is kept (the rule before "ranked"; for
//     studies of each arm's own outcome).
// The better answer: a success before a failure, then the lower best merit (BetterAnswer).
// An arm whose answer the rule did not need has ArmSummary::status "not_needed" whether it never
// started, was stopped or (with threads to spare) happened to finish first: its entry carries no answer
// (its time_to_finish_ms is how long it ran, 0 if never started) and it counts as no answer of that arm,
// neither a success nor a failure; report's per-arm tables leave it out.
//
// Time: every arm is timed from its own start (TrialResult::arms: what planning with it alone took), and
// the trial from its start until its answer is known: the first arm's end when it was enough (with
// "ranked"), else the end of the last arm that ran (with one thread the arms run one after the other, so
// that is their sum). time_to_best_ms (and merit.csv's wall_ms) is on the trial's clock too. A stopped
// arm returns at its next check, which for the OMPL peers' goal-set planner is its end: the call may
// outlast the trial's time_to_finish_ms.
#pragma once

#include <memory>
#include <vector>

#include "planner/trial/arm_schedule.h"
#include "planner/trial/trial.h"

namespace switchopt {

// "right" -> {right}, "left" -> {left}, "both" -> {right, left}; std::invalid_argument otherwise.
std::vector<Arm> ArmsOf(const std::string& arm_option);

// One World per arm a trial plans with, for one scene.
class TrialWorlds {
 public:
  // Loads the scene file (shipped or the user's: TrialScenePath) for each arm of `arm_option`, with the
  // query distance set.
  TrialWorlds(const std::string& scene_path, const std::string& arm_option, double query_distance_m);
  // The same for a shipped scene by id.
  TrialWorlds(int scene_id, const std::string& arm_option, double query_distance_m)
      : TrialWorlds(ScenePath(scene_id), arm_option, query_distance_m) {}
  // The World of `arm`; std::invalid_argument if that arm was not loaded.
  const World& Get(Arm arm) const;
  const World& Get(const std::string& arm_name) const { return Get(ParseArm(arm_name)); }
  const std::vector<Arm>& arms() const { return arms_; }
  // The first loaded arm's World: for what does not depend on the arm (the scene's objects).
  const World& Any() const { return Get(arms_.front()); }

 private:
  std::vector<Arm> arms_;
  std::unique_ptr<World> right_, left_;
};

// Runs options.method with the arms of options.arm (each must be loaded in `worlds`) by options.arm_rule.
// Throws NoReachableGrasp when no arm has a reachable candidate (naming each arm's reason), the first
// arm's exception when no arm has an answer and one threw, and std::invalid_argument for invalid options.
// The result is the kept arm's trial, with `arm` and `arms` (every arm, in the order right, left) filled in.
TrialResult RunArmTrial(const TrialWorlds& worlds, const TrialOptions& options);
// The same on a grasp set made before (TrialGraspSet of options with either arm's World: the set does not
// depend on the arm), so that a bench builds each (scene, object) set once for all its methods and seeds.
TrialResult RunArmTrial(const TrialWorlds& worlds, const TrialOptions& options, const GraspSet& grasps);

// The trial's result from its arms' outcomes (ranked_arms[k] ran as outcomes[k], in rank order): the kept
// arm's trial (the first arm's answer when it was enough, else the better answer, the earlier-ranked on a tie) with its times
// on the trial's clock, time_to_finish_ms = AnswerKnownMs, and `arms` in the order right, left. Throws as
// RunArmTrial when no arm planned.
TrialResult ArmTrialAnswer(const std::vector<Arm>& ranked_arms, const std::vector<ArmOutcome>& outcomes);

// The arm rule's ranking: the median distance (m) from the shoulder of `world`'s arm at the start
// configuration to the grasp positions of `grasps`.
double ShoulderToGraspsMedianM(const World& world, const GraspSet& grasps);

// Whether answer a is better than b: a success before a failure, then the lower best merit.
bool BetterAnswer(const TrialResult& a, const TrialResult& b);

}  // namespace switchopt
