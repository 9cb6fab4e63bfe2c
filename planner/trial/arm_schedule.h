// ScheduleArms: when each arm of a dual-arm trial runs and which arms' answers count, under the arm rule
// of planner/trial/arm_trial.h, apart from what an arm's run is (RunArmTrial plans; tests hand in
// runs of hand-made durations and outcomes). Times in ms.
#pragma once

#include <atomic>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "planner/trial_data/trial_result.h"
#include "sim/worker_pool.h"

namespace switchopt {

// ArmSummary::status values.
inline constexpr const char* kArmPlanned = "planned";
inline constexpr const char* kArmNoReachableGrasp = "no_reachable_grasp";
inline constexpr const char* kArmError = "error";
inline constexpr const char* kArmNotNeeded = "not_needed";

// One arm's run, in rank order.
struct ArmOutcome {
  std::string status;                // one of the values above
  std::optional<TrialResult> result; // set exactly when status is "planned"
  std::string error;                 // no reachable grasp, or what the run threw
  std::exception_ptr failure;        // what the run threw, other than NoReachableGrasp and TrialStopped
  double start_ms = 0;               // since the schedule's start (0 if it never started)
  double own_ms = 0;                 // from its own start until it returned (0 if it never started)
};

// Runs arm k (rank order) with `threads` threads of the pool; throws TrialStopped once *stop is set (when
// stop is not null), NoReachableGrasp, or anything else it fails with.
using ArmRun = std::function<TrialResult(int k, const std::atomic<bool>* stop, int threads)>;

// Runs `count` arms by `rule` ("ranked" or "all", TrialOptions::arm_rule) on `pool` with `threads`
// threads in all: concurrently, each on threads / count, when count > 1, threads >= 2 and not `in_turn`,
// else one after the other in rank order, each with all `threads` (`in_turn`: for a method whose own
// work spreads over threads, Strategy::SpreadsOverThreads, so that a first arm that is enough ends sooner). Under "ranked" the arms after the first are "not_needed" once the first's
// answer is enough: a success with best merit <= enough_merit (never started, stopped, or finished: the
// outcome does not depend on timing).
std::vector<ArmOutcome> ScheduleArms(int count, const std::string& rule, double enough_merit, int threads,
                                     WorkerPool& pool, const ArmRun& run, bool in_turn = false);

// When the answer is known (ms since the schedule's start): the latest end of the arms that count (whose
// status is not "not_needed"); a planned arm ends at its result's time_to_finish_ms (its strategy's end,
// as a one-arm trial's), any other when its run returned.
double AnswerKnownMs(const std::vector<ArmOutcome>& outcomes);

}  // namespace switchopt
