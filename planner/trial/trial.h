// RunTrial: one (scene, object, method, seed) trial: grasp set, per-trial IK cache, the method's strategy
// on the SQP solver, then the collision check of the answer. Times are wall-clock from the start of
// optimization (after the grasp set exists: the paper's grasp sets are precomputed), IK included.
#pragma once

#include <atomic>
#include <chrono>
#include <string>

#include "planner/grasp/grasp.h"
#include "planner/strategy/trial_context.h"
#include "planner/trial_data/trial_options.h"
#include "planner/trial_data/trial_result.h"
#include "sim/world.h"

namespace switchopt {

struct NoReachableGrasp : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One trial with the World's arm (options.arm is not consulted: planner/trial/arm_trial.h chooses arms).
// The World must have options.problem.query_distance_m as its query distance. Throws std::invalid_argument
// for invalid options or an unknown object, NoReachableGrasp when no candidate passes IK.
TrialResult RunTrial(const World& world, const TrialOptions& options);
// The same on a given grasp set (options' scene, object and GraspSetKey must be the set's), timed from the call.
TrialResult RunTrial(const World& world, const TrialOptions& options, const GraspSet& grasps);
// The same on a given grasp set, with times measured from `start` (which may lie before the call: the
// dual-arm trial measures both arms from one start), its parallel loops on `pool` (at most
// options.threads of its threads: the dual-arm trial shares one pool between the arms). With a `stop`
// flag, throws TrialStopped at the first IK lookup, SQP step, switch or recorded answer after it is set.
TrialResult RunTrialOnGrasps(const World& world, const TrialOptions& options, const GraspSet& grasps,
                             std::chrono::steady_clock::time_point start, WorkerPool& pool,
                             const std::atomic<bool>* stop = nullptr);
// Path repair (TrialOptions::repair_rounds), the same for every method that allows it: while the path of
// rec.best() collides between the constrained samples, constrain the first and the deepest colliding
// sample of every colliding segment (in solver.evaluator()) and optimize on from rec.best() on its target,
// judging the best on the repaired problem. Returns the number of rounds used.
int RepairPath(const TrialOptions& options, TrialRecorder& rec, SqpSolver& solver);
// The grasp set a trial plans toward: options.grasp_file's (planner/grasp/grasp_file.h), else options.grasps
// generated candidates (options.grasp_seed).
GraspSet TrialGraspSet(const World& world, const TrialOptions& options);
// Everything TrialGraspSet's answer depends on besides the World (object, candidate count, grasp seed,
// standoff, grasp file) as one string: options with equal keys get the same set from the same World.
std::string GraspSetKey(const TrialOptions& options);

// The seeded order of candidate positions a trial considers; depends on (scene, object, seed) only, so
// every method of a trial starts from the same initial target (the first reachable one).
std::vector<int> CandidateOrder(uint64_t scene_key, const std::string& object, uint64_t seed, int count);
// The scene part of that seed: a shipped scene's id, a scene file's content hash (so a renamed copy of a
// file gives the same trials).
uint64_t SceneKey(const TrialOptions& options, const World& world);
// The scene file a trial loads: options.scene_file, else the shipped scene's path.
std::string TrialScenePath(const TrialOptions& options);

}  // namespace switchopt
