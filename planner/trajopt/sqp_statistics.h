// SqpStatistics: what the SQP solver did, counted and timed in the spirit of Ceres' Solver::Summary.
// Plain data (no Ceres): SqpSolver keeps one over its whole life, SolveSummary holds a solve's share, and
// TrialResult the trial's (serialized to result.json as "solve", planner/trial_data/trial_result_json.cc).
#pragma once

namespace switchopt {

struct SqpStatistics {
  int steps = 0;                // SqpSolver::Step() calls that linearized (a converged solver's Step() does nothing)
  int accepted_steps = 0;       // subproblem solutions accepted by the improvement ratio (the trajectory changed)
  int rejected_steps = 0;       // subproblem solutions rejected by it (the trust box shrank and the step re-solved)
  int subproblem_solves = 0;    // Ceres solves: accepted + rejected + those that predicted no improvement
  int subproblem_failures = 0;  // Ceres solves that ended in FAILURE (the step then counts as no predicted improvement)
  int penalty_increases = 0;    // convexifications that ended with constraints violated and the penalty raised
  double linearize_ms = 0;      // building subproblems: kinematics, Jacobians, collision gradients (wall clock)
  double subproblem_ms = 0;     // inside ceres::Solve (wall clock)
  double evaluate_ms = 0;       // exact merits of subproblem solutions and of every (re)start (wall clock)

  // The share of the work done since `before` (an earlier copy of the same counters).
  SqpStatistics Since(const SqpStatistics& before) const {
    SqpStatistics d;
    d.steps = steps - before.steps;
    d.accepted_steps = accepted_steps - before.accepted_steps;
    d.rejected_steps = rejected_steps - before.rejected_steps;
    d.subproblem_solves = subproblem_solves - before.subproblem_solves;
    d.subproblem_failures = subproblem_failures - before.subproblem_failures;
    d.penalty_increases = penalty_increases - before.penalty_increases;
    d.linearize_ms = linearize_ms - before.linearize_ms;
    d.subproblem_ms = subproblem_ms - before.subproblem_ms;
    d.evaluate_ms = evaluate_ms - before.evaluate_ms;
    return d;
  }

  // The counters and times of this work and `other`'s together (e.g. two solvers of one trial).
  SqpStatistics Plus(const SqpStatistics& other) const {
    SqpStatistics s = *this;
    s.steps += other.steps;
    s.accepted_steps += other.accepted_steps;
    s.rejected_steps += other.rejected_steps;
    s.subproblem_solves += other.subproblem_solves;
    s.subproblem_failures += other.subproblem_failures;
    s.penalty_increases += other.penalty_increases;
    s.linearize_ms += other.linearize_ms;
    s.subproblem_ms += other.subproblem_ms;
    s.evaluate_ms += other.evaluate_ms;
    return s;
  }
};

}  // namespace switchopt
