// SqpSolver: TrajOpt-style penalty SQP with an L-infinity trust region, one step at a time, on Ceres.
//
// Each Step() linearizes the grasping-frame poses and the collision distances at the current trajectory,
// solves the convex subproblem (affine costs + penalty * hinge(margin - linearized distance), inside the
// trust box intersected with the joint limits, which Ceres takes as parameter bounds) with Ceres, and
// accepts or rejects the result by the exact improvement of the SQP merit
//     phi = J(x) + penalty * sum(violations^2)
// against the model's predicted improvement. The penalty is quadratic rather than TrajOpt's L1 so that
// every subproblem is a plain (piecewise-)linear least-squares problem that Gauss-Newton solves in a few
// iterations; the growing penalty drives violations below constraint_tolerance_m instead. Rejected steps shrink the box and re-solve. When the box
// collapses or the model predicts no improvement while constraints stay violated, the penalty grows.
//
// The merit the paper monitors (eq. 7, m = J + ||g||_2) is reported with every step: strategies use it.
// The solver knows nothing of grasp sets or switching: a strategy calls SetTarget/SetTrajectory between steps.
#pragma once

#include <ceres/ceres.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planner/trajopt/sqp_statistics.h"
#include "planner/trajopt/trajectory_evaluator.h"

namespace switchopt {

// Defaults follow TrajOpt's (facts trajopt_reference.md §1) unless noted.
struct SqpOptions {
  double initial_trust_box = 0.1;        // L-infinity box on the step (rad / m)
  double min_trust_box = 1e-4;
  double trust_shrink_ratio = 0.1;
  double trust_expand_ratio = 1.5;
  double max_trust_box = 0.5;            // project choice: keeps linearizations meaningful
  double improve_ratio_threshold = 0.25;
  double min_approx_improve = 1e-6;      // project choice (TrajOpt: 1e-4, too coarse for merits ~1e-3)
  double min_approx_improve_frac = 1e-4; // of the current SQP merit
  double initial_penalty = 1000.0;       // per m^2 (TrajOpt's L1 10 per m matches at 1 cm)
  double penalty_increase_ratio = 10.0;
  int max_penalty_increases = 5;
  double constraint_tolerance_m = 1e-4;
  // Ceres LM iterations per subproblem: inexact solves are fine (the SQP re-linearizes). Project choice,
  // together with the LM start below (2026-12-17, `bench --methods switchopt,single --trials 6 --seed0 9500
  // --jobs 1`, 150 trials per method, against Ceres' own start afresh with 5 iterations, the old default;
  // planner/PERFORMANCE.md, "Warm LM radius by default"): SwitchOpt 137 -> 138 successes, median time to
  // finish 189 -> 86 ms, best merit per pair 1.04x (geometric mean); Single-Goal 132 -> 137, 210 -> 60 ms,
  // 0.88x. With 2 iterations SwitchOpt's best merits were 1.10x; letting the carried radius fall below the
  // initial one made the SQP crawl on some pairs (90th percentile of steps 1.6x).
  int subproblem_iterations = 3;
  // Ceres' projected line search after each LM step (the trust box and joint limits are parameter bounds):
  // "bisection", "quadratic" or "cubic" (Ceres' default). Project choice: bisection needs no gradients at
  // trial points; on 112 SwitchOpt trials it took the median from 115 to 74 iterations and 558 to 385 ms,
  // success 99.1 -> 100 %; quadratic was cheaper per solve but needed more iterations (131 vs 109).
  std::string subproblem_line_search = "bisection";
  // The most trial steps of that line search (Solver::Options::max_num_line_search_step_size_iterations;
  // 0 turns it off). The search starts at the full LM step and halves it until Armijo's sufficient decrease
  // holds, measured against the slope of the unprojected step: where the step pushes coordinates already on
  // their bounds, the projected points never satisfy it, the search runs out, and Ceres takes the full step,
  // which LM then rejects. Such exhausted searches are most of a solve's residual evaluations (58 per solve
  // on BM_SqpStep). Default Ceres' own 20: capped at 10 (38 per solve) answers change, `single` lost one
  // of 75 successes on 25 pairs and neither method finished sooner (planner/PERFORMANCE.md, "The SQP step").
  int subproblem_line_search_iterations = 20;
  // Ceres LM's initial trust-region radius per subproblem (Solver::Options::initial_trust_region_radius, in
  // Ceres' Jacobi-scaled units: LM's damping starts at 1 / radius times the diagonal of the scaled J'J).
  // Ceres' own 1e4 is nearly Gauss-Newton: its steps leave the trust box and switch on hinges the model
  // ignored; on BM_SqpStep's steps half of its LM iterations were rejected (2.55 of 5 successful) and a
  // 5-iteration solve reached 31 % of the decrease of the subproblem's optimum (200 iterations). Project
  // choice 10, with subproblem_warm_radius (see subproblem_iterations for the measurement).
  double subproblem_initial_radius = 10.0;
  // Whether each subproblem after the first of an Init / SetTrajectory starts Ceres LM at the radius the
  // previous solve ended with, when that is larger (up to 1e6), instead of at subproblem_initial_radius: LM
  // grows toward Gauss-Newton where its steps succeed and keeps that from solve to solve, and never starts
  // more damped than the initial radius (a radius carried downward shrank until steps barely moved and the
  // SQP crawled). A solve from a carried radius that predicts less than the SQP's minimum improvement is
  // repeated from subproblem_initial_radius (SqpStatistics::cold_lm_retries): only a solve from the initial
  // radius ends a convexification, as without warm radii.
  bool subproblem_warm_radius = true;
  // Ceres' function_tolerance per subproblem: LM stops once an iteration would lower the model by less than
  // this fraction of its cost, and drops that iteration's step. At 1e-3 (2.4 instead of 5 LM iterations per
  // solve) or 1e-4 the SQP stopped early on steps it still needed: on 25 pairs SwitchOpt's median best merit
  // went 0.0044 -> 0.0069 / 0.0050, so the project keeps 1e-10, which never ends a solve early.
  double subproblem_function_tolerance = 1e-10;
  // Stagnation (SolveUntilStagnation): stop when the best paper merit improved by less than
  // stagnation_rel * best (or 1e-7 absolute) over the last stagnation_window steps, or after max_steps.
  int stagnation_window = 10;
  double stagnation_rel = 1e-3;
  int max_steps = 300;
  std::string Validate() const;
};

struct StepResult {
  int step = 0;                 // 1-based count of Step() calls since Init/SetTrajectory
  double merit = 0;             // eq. 7 at the (possibly unchanged) current trajectory
  double cost = 0;              // J(x)
  double violation = 0;         // ||g(x)||_2 (m)
  double penalized_merit = 0;   // phi at the current penalty
  bool accepted = false;        // the trajectory changed
  double trust_box = 0;
  double penalty = 0;
  bool converged = false;       // nothing more to gain: box collapsed with constraints met, or penalty exhausted
  int subproblems = 0;          // Ceres solves in this step
};

struct Snapshot {
  Trajectory x;
  GraspTarget target;
  MeritTerms terms;
  int step = 0;
};

// One SolveUntilStagnation, in the spirit of Ceres' Solver::Summary.
struct SolveSummary {
  int steps = 0;                // Step() calls
  std::string termination;      // why it stopped: "converged", "stagnation", "max_steps"
  // The reason in words: for "converged" SqpSolver::convergence_message() (which says whether the
  // constraints were met or the penalty ran out, and whether a Ceres failure ended it).
  std::string message;
  double best_merit = 0;
  SqpStatistics statistics;     // this solve's share of the solver's counters and times
};

// The stagnation rule (SqpOptions::stagnation_window / stagnation_rel): the lowest of `merits` improved by
// less than rel * lowest (or 1e-7 absolute) over the last `window` values. False with `window` values or fewer.
bool MeritStagnated(const std::vector<double>& merits, int window, double rel);

class SqpSolver {
 public:
  SqpSolver(const World& world, const ProblemOptions& problem, const SqpOptions& options,
            const std::string& target_object);
  ~SqpSolver();

  // Starts at x0 toward target: trust box and penalty reset, merit evaluated, best snapshot = x0.
  void Init(const GraspTarget& target, const Trajectory& x0);
  StepResult Step();
  // Between steps. SetTarget keeps the trajectory (fingers are moved onto the new target's schedule);
  // SetTrajectory restarts the trust region and penalty at x (the SQP "re-initialization" of a switch).
  void SetTarget(const GraspTarget& target);
  void SetTrajectory(const Trajectory& x);
  // Steps until converged, stagnant or max_steps (options' unless given); `on_step` (optional) sees every step.
  SolveSummary SolveUntilStagnation(const std::function<void(const StepResult&)>& on_step = {}, int max_steps = -1);

  const Trajectory& trajectory() const { return x_; }
  const GraspTarget& target() const { return target_; }
  const MeritTerms& terms() const { return terms_; }
  double merit() const { return terms_.merit(); }
  const Snapshot& best() const { return best_; }   // lowest eq.-7 merit since Init
  bool converged() const { return converged_; }
  // Why the solver converged, in words ("" while it has not): what ended the last convexification (the
  // trust box collapsed, no predicted improvement, or a failed Ceres subproblem) and the constraints then.
  const std::string& convergence_message() const { return convergence_message_; }
  // Counters and times since construction, over every Init and target.
  const SqpStatistics& statistics() const { return statistics_; }
  // The last SolveUntilStagnation's summary (steps 0 and termination "" before the first).
  const SolveSummary& last_solve() const { return last_solve_; }
  TrajectoryEvaluator& evaluator() { return evaluator_; }
  const ProblemOptions& problem() const { return problem_; }
  const SqpOptions& options() const { return options_; }

 private:
  struct Subproblem;
  void Reset(const Trajectory& x);
  double Phi(const MeritTerms& t) const { return t.cost.total() + penalty_ * t.violation_l2 * t.violation_l2; }
  // Refills the subproblem at x_ (the current trajectory).
  void Linearize();
  // Solves the subproblem inside the trust box: returns the model's predicted improvement (0 when Ceres
  // failed, with subproblem_failure_ set).
  double SolveSubproblem(Trajectory* x_new);
  MeritTerms TimedEvaluate(const Trajectory& x);
  // `why`: what ended the convexification, for convergence_message().
  void OnConvexificationConverged(const std::string& why);
  StepResult Result(bool accepted, int subproblems) const;
  void UpdateBest();

  const World& world_;
  ProblemOptions problem_;
  SqpOptions options_;
  ceres::Solver::Options ceres_options_;  // from options_, once
  TrajectoryEvaluator evaluator_;
  std::unique_ptr<Subproblem> sub_;       // built once, refilled by every Linearize
  GraspTarget target_;
  std::vector<JointVector> lower_, upper_;  // joint and finger bounds per waypoint for target_ (set by Reset)
  Trajectory x_;
  MeritTerms terms_;
  Snapshot best_;
  double trust_box_ = 0, penalty_ = 0;
  double lm_radius_ = 0;                  // Ceres LM's radius for the next subproblem (Reset sets the initial)
  int penalty_increases_ = 0, steps_ = 0;
  bool converged_ = false;
  std::string convergence_message_, subproblem_failure_;
  SqpStatistics statistics_;
  SolveSummary last_solve_;
};

}  // namespace switchopt
