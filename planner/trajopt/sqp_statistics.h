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
  int cold_lm_retries = 0;      // subproblems solved again from the initial LM radius before a convexification
                                // could end on a carried radius's small prediction (SqpOptions::subproblem_warm_radius)
  double linearize_ms = 0;      // building subproblems: kinematics, Jacobians, collision gradients (wall clock)
  double subproblem_ms = 0;     // inside ceres::Solve (wall clock)
  double evaluate_ms = 0;       // exact merits of subproblem solutions and of every (re)start (wall clock)
  // Inside the Ceres solves, from their Solver::Summary (planner_bench reports them; not in result.json).
  int lm_iterations = 0;           // LM iterations (Ceres' iteration 0, the start, not counted)
  int lm_rejected = 0;             // of them, steps Ceres rejected (its radius shrank)
  int residual_evaluations = 0;    // cost-only evaluations of the whole subproblem (line search included)
  int jacobian_evaluations = 0;    // evaluations with Jacobians (the start and every accepted LM step)
  int line_search_steps = 0;       // projected line-search contractions after the first trial step
  double linear_solver_ms = 0;     // Ceres' linear solver (CHOLMOD)
  double residual_eval_ms = 0;     // Ceres' cost-only evaluations
  double jacobian_eval_ms = 0;     // Ceres' evaluations with Jacobians

  // The share of the work done since `before` (an earlier copy of the same counters).
  SqpStatistics Since(const SqpStatistics& before) const {
    SqpStatistics d;
    d.steps = steps - before.steps;
    d.accepted_steps = accepted_steps - before.accepted_steps;
    d.rejected_steps = rejected_steps - before.rejected_steps;
    d.subproblem_solves = subproblem_solves - before.subproblem_solves;
    d.subproblem_failures = subproblem_failures - before.subproblem_failures;
    d.penalty_increases = penalty_increases - before.penalty_increases;
    d.cold_lm_retries = cold_lm_retries - before.cold_lm_retries;
    d.linearize_ms = linearize_ms - before.linearize_ms;
    d.subproblem_ms = subproblem_ms - before.subproblem_ms;
    d.evaluate_ms = evaluate_ms - before.evaluate_ms;
    d.lm_iterations = lm_iterations - before.lm_iterations;
    d.lm_rejected = lm_rejected - before.lm_rejected;
    d.residual_evaluations = residual_evaluations - before.residual_evaluations;
    d.jacobian_evaluations = jacobian_evaluations - before.jacobian_evaluations;
    d.line_search_steps = line_search_steps - before.line_search_steps;
    d.linear_solver_ms = linear_solver_ms - before.linear_solver_ms;
    d.residual_eval_ms = residual_eval_ms - before.residual_eval_ms;
    d.jacobian_eval_ms = jacobian_eval_ms - before.jacobian_eval_ms;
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
    s.cold_lm_retries += other.cold_lm_retries;
    s.linearize_ms += other.linearize_ms;
    s.subproblem_ms += other.subproblem_ms;
    s.evaluate_ms += other.evaluate_ms;
    s.lm_iterations += other.lm_iterations;
    s.lm_rejected += other.lm_rejected;
    s.residual_evaluations += other.residual_evaluations;
    s.jacobian_evaluations += other.jacobian_evaluations;
    s.line_search_steps += other.line_search_steps;
    s.linear_solver_ms += other.linear_solver_ms;
    s.residual_eval_ms += other.residual_eval_ms;
    s.jacobian_eval_ms += other.jacobian_eval_ms;
    return s;
  }
};

}  // namespace switchopt
