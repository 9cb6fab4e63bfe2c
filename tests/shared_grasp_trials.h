// Trials of one test suite on one grasp set, as a bench shares one set between its trials: RunTrial is
// TrialGraspSet (a generation: ~0.3 s in Release, ~9 s in CI's sanitizer pass) then RunTrialOnGrasps, and
// a suite that runs many trials toward the same set need not generate it each time. TrialGraspSet itself
// is grasp_set_cache_test's and arm_trial_test's subject.
#pragma once

#include "planner/trial/trial.h"

namespace switchopt::testing {

class SharedGraspTrials {
 public:
  // The set of `key`'s scene and GraspSetKey, on `world` (kept by reference).
  SharedGraspTrials(const World& world, const TrialOptions& key)
      : world_(world), key_(key), grasps_(TrialGraspSet(world, key)) {}

  // RunTrial(world, o), on the shared set when `o` asks for that set (method, seed and budgets are not part
  // of a grasp set), else through RunTrial itself.
  TrialResult Run(const TrialOptions& o) const {
    if (o.scene != key_.scene || GraspSetKey(o) != GraspSetKey(key_)) return RunTrial(world_, o);
    return RunTrial(world_, o, grasps_);
  }

  const GraspSet& grasps() const { return grasps_; }

 private:
  const World& world_;
  const TrialOptions key_;
  const GraspSet grasps_;
};

}  // namespace switchopt::testing
