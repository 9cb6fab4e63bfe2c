#include "planner/trajopt/sqp_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "planner/trajopt/affine_chain.h"
#include "planner/trajopt/linearized_residuals.h"
#include "sim/wall_clock.h"

namespace switchopt {
namespace {

// SqpOptions::subproblem_line_search's names; false for any other.
bool LineSearchType(const std::string& name, ceres::LineSearchInterpolationType* type) {
  if (name == "bisection") *type = ceres::BISECTION;
  else if (name == "quadratic") *type = ceres::QUADRATIC;
  else if (name == "cubic") *type = ceres::CUBIC;
  else return false;
  return true;
}

// The Ceres settings of every subproblem solve (fixed per solver).
ceres::Solver::Options SubproblemSolverOptions(const SqpOptions& o) {
  ceres::Solver::Options opts;
  opts.minimizer_type = ceres::TRUST_REGION;
  opts.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  opts.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;  // the normal equations are block-tridiagonal
  opts.max_num_iterations = o.subproblem_iterations;
  opts.initial_trust_region_radius = o.subproblem_initial_radius;
  opts.num_threads = 1;
  opts.logging_type = ceres::SILENT;
  opts.function_tolerance = o.subproblem_function_tolerance;
  opts.gradient_tolerance = 1e-12;
  opts.parameter_tolerance = 1e-10;
  LineSearchType(o.subproblem_line_search, &opts.line_search_interpolation_type);  // validated before
  opts.max_num_line_search_step_size_iterations = o.subproblem_line_search_iterations;
  return opts;
}

// SqpOptions::subproblem_warm_radius carries the LM radius up to this at most.
constexpr double kMaxWarmRadius = 1e6;

using Clock = WallClock;

// Three significant digits, for the termination messages.
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// Adds one Ceres solve's iterations, evaluations and time splits to `s`.
void CountCeresWork(const ceres::Solver::Summary& summary, SqpStatistics* s) {
  // Ceres counts its iteration 0 (the start) as a successful step.
  s->lm_iterations += std::max(0, summary.num_successful_steps - 1) + summary.num_unsuccessful_steps;
  s->lm_rejected += summary.num_unsuccessful_steps;
  s->residual_evaluations += summary.num_residual_evaluations;
  s->jacobian_evaluations += summary.num_jacobian_evaluations;
  s->line_search_steps += summary.num_line_search_steps;
  s->linear_solver_ms += 1e3 * summary.linear_solver_time_in_seconds;
  s->residual_eval_ms += 1e3 * summary.residual_evaluation_time_in_seconds;
  s->jacobian_eval_ms += 1e3 * summary.jacobian_evaluation_time_in_seconds;
}

}  // namespace

std::string SqpOptions::Validate() const {
  if (!(initial_trust_box > 0 && min_trust_box > 0 && min_trust_box < initial_trust_box &&
        initial_trust_box <= max_trust_box))
    return "trust boxes must satisfy 0 < min_trust_box < initial_trust_box <= max_trust_box";
  if (!(trust_shrink_ratio > 0 && trust_shrink_ratio < 1)) return "trust_shrink_ratio must be in (0, 1)";
  if (!(trust_expand_ratio >= 1)) return "trust_expand_ratio must be >= 1";
  if (!(improve_ratio_threshold > 0 && improve_ratio_threshold < 1)) return "improve_ratio_threshold must be in (0, 1)";
  if (!(min_approx_improve >= 0 && min_approx_improve_frac >= 0)) return "min_approx_improve(_frac) must be >= 0";
  if (!(initial_penalty > 0 && penalty_increase_ratio > 1 && max_penalty_increases >= 0))
    return "penalty settings must satisfy initial_penalty > 0, increase ratio > 1, increases >= 0";
  if (!(constraint_tolerance_m >= 0)) return "constraint_tolerance_m must be >= 0";
  if (subproblem_iterations < 1) return "subproblem_iterations must be >= 1";
  if (!(subproblem_initial_radius > 0 && subproblem_initial_radius <= 1e16))
    return "subproblem_initial_radius must be in (0, 1e16] (Ceres' max_trust_region_radius)";
  if (!(subproblem_function_tolerance >= 0 && subproblem_function_tolerance < 1))
    return "subproblem_function_tolerance must be in [0, 1)";
  if (ceres::LineSearchInterpolationType t; !LineSearchType(subproblem_line_search, &t))
    return "subproblem_line_search must be bisection, quadratic or cubic (got '" + subproblem_line_search + "')";
  if (subproblem_line_search_iterations < 0 || subproblem_line_search_iterations > 100)
    return "subproblem_line_search_iterations must be in [0, 100]";
  if (stagnation_window < 1 || !(stagnation_rel >= 0) || max_steps < 1)
    return "stagnation_window >= 1, stagnation_rel >= 0 and max_steps >= 1 are required";
  return "";
}

// The convexified subproblem over waypoints 1..N-1, built once per solver: the Ceres problem, its parameter
// blocks and its residual blocks (one LinearizedBlock per segment, blocks[k] on (x_{k-1}, x_k)) persist;
// every Linearize() refills the blocks' rows in place at the new linearization point x0.
struct SqpSolver::Subproblem {
  explicit Subproblem(int n);
  ceres::Problem problem;
  Trajectory x0, x;                       // x holds Ceres' parameter blocks (never resized)
  std::vector<std::unique_ptr<LinearizedBlock>> blocks;  // [1..n-1]; [0] unused
  std::vector<LinearizedBlock*> block_ptrs;              // the same, for AffineChain::Emit
  AffineChain chain;                                     // the costs' rows, gathered before they are emitted
};

namespace {

ceres::Problem::Options PersistentProblemOptions() {
  ceres::Problem::Options o;
  o.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // the blocks belong to the Subproblem
  return o;
}

}  // namespace

SqpSolver::Subproblem::Subproblem(int n)
    : problem(PersistentProblemOptions()),
      x0(n, JointVector::Zero()),
      x(n, JointVector::Zero()),
      blocks(n),
      block_ptrs(n, nullptr),
      chain(n) {
  for (int i = 1; i < n; ++i) problem.AddParameterBlock(x[i].data(), kDof);
  for (int k = 1; k < n; ++k) {
    blocks[k] = std::make_unique<LinearizedBlock>(/*two_waypoints=*/k >= 2);
    block_ptrs[k] = blocks[k].get();
    // Ceres checks the residual count when a block is added: one placeholder row until the first Linearize.
    blocks[k]->Reset(x0[k - 1], x0[k], 1.0);
    blocks[k]->AddHingeB(0.0, LinearizedBlock::RowVector::Zero());
    blocks[k]->Finish();
    if (k >= 2) problem.AddResidualBlock(blocks[k].get(), nullptr, x[k - 1].data(), x[k].data());
    else problem.AddResidualBlock(blocks[k].get(), nullptr, x[k].data());
  }
}

SqpSolver::~SqpSolver() = default;

namespace {

using Block = LinearizedBlock::Rows;

Eigen::Matrix<double, kPoseRows, 1> PoseWeights(double w_pos, double w_rot) {
  Eigen::Matrix<double, kPoseRows, 1> w;
  w.head<3>().setConstant(std::sqrt(2.0 * w_pos));  // Ceres minimizes 0.5 |r|^2
  w.tail<9>().setConstant(std::sqrt(2.0 * w_rot));
  return w;
}

}  // namespace

bool MeritStagnated(const std::vector<double>& merits, int window, double rel) {
  if (static_cast<int>(merits.size()) <= window) return false;
  const double before = *std::min_element(merits.begin(), merits.end() - window);
  const double now = std::min(before, *std::min_element(merits.end() - window, merits.end()));
  return before - now < std::max(1e-7, rel * now);
}

SqpSolver::SqpSolver(const World& world, const ProblemOptions& problem, const SqpOptions& options,
                     const std::string& target_object)
    : world_(world), problem_(problem), options_(options), evaluator_(world, problem, target_object) {
  if (const std::string e = problem.Validate(); !e.empty()) throw std::invalid_argument("problem options: " + e);
  if (const std::string e = options.Validate(); !e.empty()) throw std::invalid_argument("SQP options: " + e);
  ceres_options_ = SubproblemSolverOptions(options_);
  sub_ = std::make_unique<Subproblem>(problem_.num_waypoints);
}

void SqpSolver::Init(const GraspTarget& target, const Trajectory& x0) {
  target_ = target;
  best_ = Snapshot{};
  best_.terms.cost.goal = INFINITY;
  Reset(x0);
}

void SqpSolver::Reset(const Trajectory& x) {
  if (static_cast<int>(x.size()) != problem_.num_waypoints)
    throw std::invalid_argument("trajectory has " + std::to_string(x.size()) + " waypoints, expected " +
                                std::to_string(problem_.num_waypoints));
  x_ = x;
  lower_.assign(problem_.num_waypoints, JointVector::Zero());
  upper_.assign(problem_.num_waypoints, JointVector::Zero());
  for (int i = 1; i < problem_.num_waypoints; ++i) {  // q_0 is the fixed start: never clamped or moved
    WaypointBounds(problem_, world_.lower_limits(), world_.upper_limits(), target_.opening_m, i, &lower_[i], &upper_[i]);
    for (int k = 0; k < kDof; ++k)
      if (!std::isfinite(x_[i][k])) throw std::invalid_argument("trajectory contains a non-finite joint value");
    x_[i] = x_[i].cwiseMax(lower_[i]).cwiseMin(upper_[i]);
  }
  trust_box_ = options_.initial_trust_box;
  penalty_ = options_.initial_penalty;
  lm_radius_ = options_.subproblem_initial_radius;
  penalty_increases_ = 0;
  steps_ = 0;
  converged_ = false;
  convergence_message_.clear();
  terms_ = TimedEvaluate(x_);
  UpdateBest();
}

MeritTerms SqpSolver::TimedEvaluate(const Trajectory& x) {
  const Clock::time_point t0 = Clock::now();
  // With the gradients: most evaluated trajectories are accepted and linearized next, and computing the
  // Jacobians while each configuration is set saves setting it again in Linearize.
  MeritTerms t = evaluator_.Evaluate(x, target_, /*with_gradients=*/true);
  statistics_.evaluate_ms += MsSince(t0);
  return t;
}

void SqpSolver::SetTarget(const GraspTarget& target) {
  target_ = target;
  const Trajectory x = x_;
  const int steps = steps_;
  const double box = trust_box_, penalty = penalty_;
  const int increases = penalty_increases_;
  Reset(x);  // moves the fingers onto the new schedule and re-evaluates
  steps_ = steps;
  trust_box_ = box;
  penalty_ = penalty;
  penalty_increases_ = increases;
}

void SqpSolver::SetTrajectory(const Trajectory& x) { Reset(x); }

void SqpSolver::UpdateBest() {
  if (terms_.merit() < best_.terms.merit()) best_ = Snapshot{x_, target_, terms_, steps_};
}

void SqpSolver::Linearize() {
  const ProblemOptions& o = problem_;
  const int n = o.num_waypoints, sw = o.standoff_waypoint();
  Subproblem& sub = *sub_;
  sub.x0 = x_;
  sub.x[0] = x_[0];  // not a parameter block: copied into every solution as is
  std::vector<const WaypointState*> s(n);
  for (int i = 0; i < n; ++i) s[i] = &evaluator_.Waypoint(i, x_[i], /*with_gradients=*/true);
  const double hinge_scale = std::sqrt(2.0 * penalty_);
  for (int k = 1; k < n; ++k) sub.blocks[k]->Reset(x_[k - 1], x_[k], hinge_scale);

  const double sv = std::sqrt(2.0 * o.w_velocity);
  const Eigen::Matrix<double, kPoseRows, 1> wc_diag = PoseWeights(o.w_cartesian_pos, o.w_cartesian_rot);
  const auto wc = wc_diag.asDiagonal();
  // Each waypoint's weighted pose-residual Jacobian serves both Cartesian terms it appears in.
  std::vector<Block> A(n);
  for (int i = 1; i < n; ++i) A[i] = wc * ComputePoseResidualJacobian(s[i]->T_world_grasp, s[i]->jacobian);
  const Block I = sv * Block::Identity(kDof, kDof);
  AffineChain& chain = sub.chain;
  chain.Clear();
  for (int i = 1; i < n; ++i) {  // segment (i - 1, i): velocity and Cartesian smoothness
    const Eigen::VectorXd r0v = sv * (x_[i] - x_[i - 1]);
    const Eigen::VectorXd r0c = wc * ComputePoseResidual(s[i]->T_world_grasp, s[i - 1]->T_world_grasp);
    if (i == 1) {  // q_0 is constant
      chain.AddB(1, r0v, I);
      chain.AddB(1, r0c, A[1]);
    } else {
      chain.Add(i, r0v, -I, I);
      chain.Add(i, r0c, -A[i - 1], A[i]);
    }
  }
  auto add_pose = [&](int i, const Pose& T_target, double w_pos, double w_rot) {
    const Eigen::Matrix<double, kPoseRows, 1> w_diag = PoseWeights(w_pos, w_rot);
    const auto w = w_diag.asDiagonal();
    chain.AddB(i, w * ComputePoseResidual(s[i]->T_world_grasp, T_target),
               Block(w * ComputePoseResidualJacobian(s[i]->T_world_grasp, s[i]->jacobian)));
  };
  add_pose(n - 1, target_.T_world_grasp, o.w_goal_pos, o.w_goal_rot);
  add_pose(sw, target_.T_world_standoff, o.w_standoff_pos, o.w_standoff_rot);
  chain.Emit(/*compress=*/true, sub.block_ptrs);

  for (int i = 1; i < n; ++i)
    for (const ContactPair& p : s[i]->contacts) sub.blocks[i]->AddHingeB(p.safety_margin_m - p.distance_m, p.gradient);
  const auto& samples = evaluator_.segment_samples();
  for (size_t k = 0; k < samples.size(); ++k) {
    const int i = samples[k].segment;
    const double t = samples[k].t;
    const JointVector q = TrajectoryEvaluator::SampleConfiguration(x_, i, t);
    for (const ContactPair& p : evaluator_.Sample(k, q, /*with_gradients=*/true).contacts) {
      const double c = p.safety_margin_m - p.distance_m;
      // The sample moves by (1 - t) dx_i + t dx_{i+1}; q_0 is constant.
      if (i == 0) sub.blocks[1]->AddHingeB(c, t * p.gradient);
      else sub.blocks[i + 1]->AddHinge(c, (1.0 - t) * p.gradient, t * p.gradient);
    }
  }
  for (int k = 1; k < n; ++k) sub.blocks[k]->Finish();
}

double SqpSolver::SolveSubproblem(Trajectory* x_new) {
  Subproblem* sub = sub_.get();
  for (int i = 1; i < problem_.num_waypoints; ++i) {
    sub->x[i] = sub->x0[i];
    for (int k = 0; k < kDof; ++k) {
      sub->problem.SetParameterLowerBound(sub->x[i].data(), k, std::max(lower_[i][k], sub->x0[i][k] - trust_box_));
      sub->problem.SetParameterUpperBound(sub->x[i].data(), k, std::min(upper_[i][k], sub->x0[i][k] + trust_box_));
    }
  }
  ceres::Solver::Summary summary;
  subproblem_failure_.clear();
  ++statistics_.subproblem_solves;
  const Clock::time_point t0 = Clock::now();
  ceres_options_.initial_trust_region_radius = lm_radius_;
  ceres::Solve(ceres_options_, &sub->problem, &summary);
  statistics_.subproblem_ms += MsSince(t0);
  CountCeresWork(summary, &statistics_);
  if (options_.subproblem_warm_radius && !summary.iterations.empty())
    lm_radius_ = std::clamp(summary.iterations.back().trust_region_radius, options_.subproblem_initial_radius,
                            std::max(options_.subproblem_initial_radius, kMaxWarmRadius));
  *x_new = sub->x;
  // The model's predicted improvement of phi: Ceres' cost is exactly the model (affine costs + penalty *
  // squared linearized hinges).
  if (summary.termination_type == ceres::FAILURE) {
    ++statistics_.subproblem_failures;
    subproblem_failure_ = summary.message.empty() ? "no message" : summary.message;
    return 0.0;
  }
  return summary.initial_cost - summary.final_cost;
}

void SqpSolver::OnConvexificationConverged(const std::string& why) {
  const bool violated = terms_.max_violation_m > options_.constraint_tolerance_m;
  if (violated && penalty_increases_ < options_.max_penalty_increases) {
    penalty_ *= options_.penalty_increase_ratio;
    ++penalty_increases_;
    ++statistics_.penalty_increases;
    trust_box_ = options_.initial_trust_box;
    return;
  }
  converged_ = true;
  convergence_message_ =
      why + "; " +
      (violated ? "constraints still violated by up to " + Num(terms_.max_violation_m) + " m after " +
                      std::to_string(penalty_increases_) + " penalty increases"
                : "constraints met (max violation " + Num(terms_.max_violation_m) + " m <= " +
                      Num(options_.constraint_tolerance_m) + " m)");
}

StepResult SqpSolver::Step() {
  if (converged_) return Result(false, 0);
  ++steps_;
  ++statistics_.steps;
  const Clock::time_point t0 = Clock::now();
  Linearize();
  statistics_.linearize_ms += MsSince(t0);
  const double phi_old = Phi(terms_);
  for (int solves = 1;; ++solves) {
    Trajectory x_new;
    const double approx_improve = SolveSubproblem(&x_new);
    const double min_improve = std::max(options_.min_approx_improve, options_.min_approx_improve_frac * phi_old);
    // ceres_options_.initial_trust_region_radius: the radius this subproblem started from.
    if (approx_improve < min_improve && ceres_options_.initial_trust_region_radius != options_.subproblem_initial_radius &&
        subproblem_failure_.empty()) {
      // From a carried (larger) LM radius a few iterations may overshoot and predict little: the
      // convexification ends only on a subproblem solved from the initial radius (SqpOptions::subproblem_warm_radius).
      lm_radius_ = options_.subproblem_initial_radius;
      ++statistics_.cold_lm_retries;
      continue;
    }
    if (approx_improve < min_improve) {
      // A failed Ceres solve predicts nothing: it ends the convexification like no predicted improvement,
      // and the message says which it was.
      OnConvexificationConverged(subproblem_failure_.empty()
                                     ? "the subproblem predicted an improvement of " + Num(approx_improve) + " < " +
                                           Num(min_improve)
                                     : "the Ceres subproblem failed (" + subproblem_failure_ + ")");
      return Result(false, solves);
    }
    const MeritTerms t = TimedEvaluate(x_new);
    const double exact_improve = phi_old - Phi(t);
    if (exact_improve > 0 && exact_improve / approx_improve >= options_.improve_ratio_threshold) {
      ++statistics_.accepted_steps;
      x_ = std::move(x_new);
      terms_ = t;
      trust_box_ = std::min(trust_box_ * options_.trust_expand_ratio, options_.max_trust_box);
      UpdateBest();
      return Result(true, solves);
    }
    ++statistics_.rejected_steps;
    trust_box_ *= options_.trust_shrink_ratio;
    if (trust_box_ < options_.min_trust_box) {
      OnConvexificationConverged("the trust box shrank below min_trust_box (" + Num(options_.min_trust_box) + ")");
      return Result(false, solves);
    }
  }
}

StepResult SqpSolver::Result(bool accepted, int subproblems) const {
  StepResult r;
  r.step = steps_;
  r.merit = terms_.merit();
  r.cost = terms_.cost.total();
  r.violation = terms_.violation_l2;
  r.penalized_merit = Phi(terms_);
  r.accepted = accepted;
  r.trust_box = trust_box_;
  r.penalty = penalty_;
  r.converged = converged_;
  r.subproblems = subproblems;
  return r;
}

SolveSummary SqpSolver::SolveUntilStagnation(const std::function<void(const StepResult&)>& on_step, int max_steps) {
  if (max_steps < 0) max_steps = options_.max_steps;
  SolveSummary summary;
  const SqpStatistics before = statistics_;
  std::vector<double> best_history;
  for (;;) {
    const StepResult r = Step();
    ++summary.steps;
    if (on_step) on_step(r);
    best_history.push_back(best_.terms.merit());
    if (r.converged) {
      summary.termination = "converged";
      summary.message = convergence_message_;
      break;
    }
    if (MeritStagnated(best_history, options_.stagnation_window, options_.stagnation_rel)) {
      summary.termination = "stagnation";
      summary.message = "the best merit improved by less than max(1e-7, " + Num(options_.stagnation_rel) +
                        " x best) over the last " + std::to_string(options_.stagnation_window) + " steps";
      break;
    }
    if (summary.steps >= max_steps) {
      summary.termination = "max_steps";
      summary.message = "stopped after " + std::to_string(max_steps) + " steps";
      break;
    }
  }
  summary.best_merit = best_.terms.merit();
  summary.statistics = statistics_.Since(before);
  last_solve_ = summary;
  return summary;
}

}  // namespace switchopt
