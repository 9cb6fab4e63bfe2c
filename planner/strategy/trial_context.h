// TrialContext: what a strategy works with during one trial (the grasp set, the per-trial IK cache, the
// SQP solver, the RNG), and the recorder that turns its steps into a TrialResult.
#pragma once

#include <atomic>
#include <chrono>
#include <optional>
#include <random>
#include <stdexcept>

#include "planner/grasp/grasp.h"
#include "planner/grasp/ik_cache.h"
#include "planner/trajopt/sqp_solver.h"
#include "planner/trial_data/trial_options.h"
#include "planner/trial_data/trial_result.h"
#include "sim/worker_pool.h"

namespace switchopt {

// Thrown out of a strategy by the recorder once the trial's stop flag is set: the trial's answer is no
// longer needed (a dual-arm trial's other arm has succeeded first: planner/trial/arm_trial.h).
struct TrialStopped : std::runtime_error {
  TrialStopped() : std::runtime_error("trial stopped: its answer is no longer needed") {}
};

// Records every SQP step (merit.csv rows), the switches, and the best trajectory of the whole trial.
// With a stop flag, every step, switch and considered answer first checks it and throws TrialStopped
// when it is set: that stops every strategy at its next step without the strategy knowing of it.
class TrialRecorder {
 public:
  explicit TrialRecorder(std::chrono::steady_clock::time_point start, const std::atomic<bool>* stop = nullptr)
      : start_(start), stop_(stop) {}
  void OnStep(const StepResult& step, const SqpSolver& solver);
  void OnSwitch(int from, int to, const std::string& kind);
  double ElapsedMs() const;

  int iterations() const { return iteration_; }
  const Snapshot& best() const { return best_; }
  double time_to_best_ms() const { return time_to_best_ms_; }
  std::vector<IterationRecord>& history() { return history_; }
  std::vector<SwitchRecord>& switches() { return switches_; }
  // Considers the solver's current state as a best candidate (e.g. right after Init).
  void ConsiderCurrent(const SqpSolver& solver);
  // Makes the solver's current state the best, whatever its merit (the problem itself changed).
  void ResetBest(const SqpSolver& solver);
  // Throws TrialStopped if the stop flag is set.
  void ThrowIfStopped() const;
  // An empty recorder on the same clock and stop flag: for work recorded apart (e.g. on another thread)
  // and appended later.
  TrialRecorder Part() const { return TrialRecorder(start_, stop_); }
  // Appends `part` as if its steps had been recorded here, after this recorder's: its iterations (history
  // and switches) are renumbered to follow this one's, and its best replaces this one's only when
  // strictly lower (keeping its own time_to_best_ms), which is the best that recording each of its states
  // here in turn would have kept. Its history rows keep their wall_ms.
  void Append(const TrialRecorder& part);

 private:
  std::chrono::steady_clock::time_point start_;
  const std::atomic<bool>* stop_;
  int iteration_ = 0;
  Snapshot best_;
  bool has_best_ = false;
  double time_to_best_ms_ = 0;
  std::vector<IterationRecord> history_;
  std::vector<SwitchRecord> switches_;
};

struct TrialContext {
  const World& world;
  const GraspSet& grasps;
  IkCache& ik;
  SqpSolver& solver;
  TrialRecorder& recorder;
  std::mt19937_64& rng;            // the strategy's own stream (exploration draws)
  const TrialOptions& options;
  WorkerPool& pool;                  // the trial's threads (shared by both arms of a RunArmTrial)
  std::vector<int> candidate_order;  // a seeded permutation of all candidates; front = the initial target
  // Cost accounting of SwitchOpt's candidate evaluation (reported in the result).
  int candidate_evaluations = 0;     // exact merit evaluations of rebuilt candidates
  int decision_points = 0;           // iterations at which candidates were scored
  double candidate_eval_ms = 0;      // wall time spent scoring candidates (IK prefetch included)
  // SQP work a strategy did on solvers of its own besides `solver` (Multi-Goal's per-worker solvers):
  // the trial's solve summary adds it to solver.statistics(), and takes the strategy's last solve from
  // last_solve when set (its last solve may have run on another solver) instead of solver.last_solve().
  SqpStatistics other_solvers{};
  std::optional<SolveSummary> last_solve{};

  GraspTarget Target(int candidate) const;
  // The paper's seed: start -> standoff IK -> grasp IK. The candidate must be reachable.
  Trajectory Seed(int candidate);
  // How many of the pool's threads this trial's loops use at most (options.threads resolved).
  int threads() const { return options.ResolvedThreads(); }
};

}  // namespace switchopt
