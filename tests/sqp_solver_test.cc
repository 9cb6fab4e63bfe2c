// SqpSolver: converges around an obstacle to a reachable goal with the trial's path repair, keeps limits
// and the start, counts its work in its summary, is deterministic; the pose residual's Jacobian matches
// finite differences (the hinge residuals': linearized_residuals_test).
#include <gtest/gtest.h>

#include <cmath>

#include "planner/path/path_check.h"
#include "planner/trajopt/pose_residual.h"
#include "planner/trajopt/sqp_solver.h"
#include "planner/trial/trial.h"
#include "tests/test_scene.h"
#include "tests/finite_difference.h"
#include "tests/sqp_presets.h"

namespace switchopt {
namespace {

Pose BackOff(const Pose& T, double d) {
  Pose s = T;
  s.position = T.position - d * (T.rotation * Eigen::Vector3d::UnitX());
  return s;
}

class SqpSolverTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // The offer pose puts the gripper at (0.83, -0.27, 0.88); the straight joint-space seed swings out to
    // y = -0.47 on the way, where a post stands.
    // The table is moved out of the way: at the offer pose the forearm would rest on it.
    const std::string bodies =
        "<body name='post'><geom name='post/box' type='box' size='0.04 0.04 0.12' pos='0.45 -0.46 0.62'/></body>";
    world_ = std::make_unique<World>(LoadRobotDescription(DefaultUrdfPath()), testing::WriteTestScene("sqp", bodies, 3.0));
    world_->SetQueryDistance(problem_.query_distance_m);
    Kinematics kin(*world_);
    kin.SetConfiguration(OfferConfiguration(RightArm()));
    target_.index = 0;
    target_.T_world_grasp = kin.FramePose(world_->FrameSite(RightArm().grasp_frame));
    target_.T_world_standoff = BackOff(target_.T_world_grasp, kDefaultStandoffM);
    target_.opening_m = 0.0;
    // Seed: straight joint interpolation start -> goal (the standoff waypoint is wherever it falls).
    JointVector mid = StartConfiguration(RightArm()) + (OfferConfiguration(RightArm()) - StartConfiguration(RightArm())) * 0.8;
    seed_ = InterpolateSeed(problem_, StartConfiguration(RightArm()), mid, OfferConfiguration(RightArm()), 0.0);
  }
  ProblemOptions problem_;
  SqpOptions sqp_;
  std::unique_ptr<World> world_;
  GraspTarget target_;
  Trajectory seed_;
};

// The solver as the trial uses it: solve with a recorder, then the trial's own path repair (RepairPath:
// constrain the samples where the straight segments of the answer collide, solve on) until the path check
// passes. The SQP's summary accounts for every step.
TEST_F(SqpSolverTest, ReachesGoalAroundObstacleWithNonIncreasingMerit) {
  SqpSolver solver(*world_, problem_, sqp_, "");
  TrialRecorder recorder(std::chrono::steady_clock::now());
  solver.Init(target_, seed_);
  recorder.ConsiderCurrent(solver);
  const double initial_violation = solver.terms().violation_l2;
  EXPECT_GT(initial_violation, 0.0) << "the seed must cross the obstacle for this test to mean anything";
  double previous_phi = INFINITY, previous_penalty = 0;
  int accepted = 0, subproblems = 0, penalty_changes = 0;
  auto non_increasing = [&](const StepResult& r) {
    if (r.penalty != previous_penalty && r.step > 1) ++penalty_changes;
    if (r.penalty != previous_penalty || r.step == 1) previous_phi = INFINITY;  // new penalty or new solve
    EXPECT_LE(r.penalized_merit, previous_phi + 1e-12) << "step " << r.step;
    previous_phi = r.penalized_merit;
    previous_penalty = r.penalty;
    accepted += r.accepted;
    subproblems += r.subproblems;
    recorder.OnStep(r, solver);
  };
  const SolveSummary summary = solver.SolveUntilStagnation(non_increasing);
  // The summary counts what the steps reported.
  EXPECT_EQ(summary.statistics.steps, summary.steps);
  EXPECT_EQ(summary.statistics.accepted_steps, accepted);
  EXPECT_EQ(summary.statistics.subproblem_solves, subproblems);
  EXPECT_GE(summary.statistics.subproblem_solves, summary.statistics.accepted_steps + summary.statistics.rejected_steps);
  EXPECT_GT(summary.statistics.rejected_steps, 0) << "the obstacle should make some steps overshoot";
  EXPECT_EQ(summary.statistics.penalty_increases, penalty_changes);
  EXPECT_EQ(summary.statistics.subproblem_failures, 0);
  ASSERT_EQ(summary.termination, "converged");
  EXPECT_EQ(summary.message, solver.convergence_message());
  // "Converged" covers penalty exhaustion with constraints still violated: the message tells them apart.
  const bool met = solver.terms().max_violation_m <= sqp_.constraint_tolerance_m;
  EXPECT_NE(summary.message.find(met ? "; constraints met" : "; constraints still violated"), std::string::npos)
      << summary.message;

  TrialOptions trial;
  trial.problem = problem_;
  trial.sqp = sqp_;
  const int rounds = RepairPath(trial, recorder, solver);
  const Snapshot& best = recorder.best();
  const PathCheck check = CheckPath(solver.evaluator(), best.x);
  EXPECT_TRUE(check.collision_free) << rounds << " rounds: " << check.first_collision << " min distance "
                                    << check.min_distance_m;
  EXPECT_LT(rounds, trial.repair_rounds);
  EXPECT_LE(best.terms.merit(), 0.03) << solver.last_solve().termination << ": " << solver.last_solve().message;
  // The solver's own counters cover the repair rounds too: one linearized step per recorded one.
  EXPECT_EQ(solver.statistics().steps, recorder.iterations());
  EXPECT_GE(rounds, 1) << "the answer's segments should need repair here, or RepairPath is not exercised";
  // The converged iterate keeps the 1 cm margins to the solver's constraint tolerance. The best snapshot
  // (lowest eq.-7 merit, which trades cost against ||g||) may sit a fraction of a millimetre inside a
  // margin; its path never touches the post.
  ASSERT_TRUE(solver.converged()) << solver.last_solve().termination;
  EXPECT_LE(solver.terms().max_violation_m, sqp_.constraint_tolerance_m);
  EXPECT_NE(solver.last_solve().message.find("; constraints met"), std::string::npos) << solver.last_solve().message;
  EXPECT_LE(best.terms.max_violation_m, 0.1 * problem_.margins.environment_m);
  // q_0 is exactly the start; no waypoint leaves the joint limits.
  EXPECT_EQ(best.x.front(), StartConfiguration(RightArm()));
  for (const JointVector& q : best.x) {
    EXPECT_TRUE((q.array() >= world_->lower_limits().array()).all());
    EXPECT_TRUE((q.array() <= world_->upper_limits().array()).all());
  }
}

// Ceres' own LM start (radius 1e4, nearly Gauss-Newton, every solve afresh, 5 iterations: the old default)
// overshoots around the post: half of its LM iterations are rejected (steps into hinges the model ignored).
// The default starts at radius 10 and then at the larger of 10 and the previous solve's final radius, so LM
// damps where the trust box binds and rejects a smaller share of its iterations (with the closed-form
// capsule-box distances 0.33 against 0.55).
TEST_F(SqpSolverTest, WarmLmRadiusRejectsFewerLmIterationsThanCeresOwnStart) {
  SqpSolver before(*world_, problem_, CeresOwnLmStart(sqp_), "");
  before.Init(target_, seed_);
  const SqpStatistics b = before.SolveUntilStagnation().statistics;
  SqpSolver now(*world_, problem_, sqp_, "");
  now.Init(target_, seed_);
  const SolveSummary n = now.SolveUntilStagnation();
  const double share_before = b.lm_rejected / double(b.lm_iterations);
  const double share_now = n.statistics.lm_rejected / double(n.statistics.lm_iterations);
  EXPECT_GT(share_before, 0.3) << "Gauss-Newton-like LM steps should overshoot around the post";
  EXPECT_LT(share_now, share_before - 0.1);
  EXPECT_EQ(n.termination, "converged") << n.message;
}

// With a carried LM radius, a convexification ends on "no predicted improvement" only after a solve from
// the initial radius predicted none. From radius 3 the carried radius grows on the post's steps, and the
// solve's end needed retries from 3; without warm radii every solve starts at the initial radius and there
// is nothing to retry.
TEST_F(SqpSolverTest, ConvexificationEndsOnlyOnASolveFromTheInitialLmRadius) {
  SqpOptions o = sqp_;
  o.subproblem_initial_radius = 3.0;
  SqpSolver warm(*world_, problem_, o, "");
  warm.Init(target_, seed_);
  const SolveSummary w = warm.SolveUntilStagnation();
  ASSERT_EQ(w.termination, "converged") << w.message;
  ASSERT_NE(w.message.find("predicted an improvement"), std::string::npos) << w.message;
  EXPECT_GE(w.statistics.cold_lm_retries, 1);
  o.subproblem_warm_radius = false;
  SqpSolver fresh(*world_, problem_, o, "");
  fresh.Init(target_, seed_);
  EXPECT_EQ(fresh.SolveUntilStagnation().statistics.cold_lm_retries, 0);
}

// The Ceres work counters add up per solve, and the line-search cap reaches Ceres: from Ceres' own LM start
// (radius 1e4 afresh, 5 iterations), on the post's steps the projected line search runs out at Ceres' cap
// of 20 (most of a solve's residual evaluations); capped at 3, no search makes more than 3 contractions per
// LM iteration; at 0 there is no line search at all.
TEST_F(SqpSolverTest, LineSearchCapBoundsCeresContractionsAndEvaluations) {
  auto solve = [&](int cap) {
    SqpOptions o = CeresOwnLmStart(sqp_);
    o.subproblem_line_search_iterations = cap;
    SqpSolver solver(*world_, problem_, o, "");
    solver.Init(target_, seed_);
    return solver.SolveUntilStagnation().statistics;
  };
  const SqpStatistics full = solve(20), capped = solve(3), none = solve(0);
  for (const SqpStatistics* s : {&full, &capped, &none}) {
    EXPECT_GT(s->subproblem_solves, 0);
    EXPECT_LE(s->lm_iterations, s->subproblem_solves * CeresOwnLmStart(sqp_).subproblem_iterations);
    EXPECT_LE(s->lm_rejected, s->lm_iterations);
    // One evaluation per LM candidate, one more per line-search trial beyond the candidate's own.
    EXPECT_GE(s->residual_evaluations, s->lm_iterations);
    EXPECT_GE(s->jacobian_evaluations, s->subproblem_solves);  // the start of every solve
  }
  EXPECT_GT(full.line_search_steps, 3 * full.lm_iterations) << "searches should run out at the default cap";
  EXPECT_GT(capped.line_search_steps, 0);
  EXPECT_LE(capped.line_search_steps, 3 * capped.lm_iterations);
  EXPECT_EQ(none.line_search_steps, 0);
  EXPECT_LT(capped.residual_evaluations / double(capped.lm_iterations), full.residual_evaluations / double(full.lm_iterations));
}

// The path check reports, per colliding segment, the first colliding sample and the deepest one (what
// path repair constrains): the seed sweeps the arm through the post.
TEST_F(SqpSolverTest, PathCheckReportsFirstAndDeepestCollisionOfEachSegment) {
  SqpSolver solver(*world_, problem_, sqp_, "");
  TrajectoryEvaluator& evaluator = solver.evaluator();
  const PathCheck check = CheckPath(evaluator, seed_);
  ASSERT_FALSE(check.collision_free);
  auto deepest_at = [&](int segment, double t) {
    evaluator.kinematics().SetConfiguration(seed_[segment] + t * (seed_[segment + 1] - seed_[segment]));
    double d = INFINITY;
    for (const ContactPair& p : evaluator.collision_query().Query(evaluator.kinematics(), false)) d = std::min(d, p.distance_m);
    return d;
  };
  int with_deeper_sample = 0;
  for (size_t k = 0; k < check.collisions.size(); ++k) {
    const auto [segment, t] = check.collisions[k];
    EXPECT_LT(deepest_at(segment, t), 0.0) << "segment " << segment << " t " << t;
    if (k + 1 < check.collisions.size() && check.collisions[k + 1].first == segment) {  // first, then deepest
      const double t_deep = check.collisions[k + 1].second;
      EXPECT_GT(t_deep, t);
      EXPECT_LT(deepest_at(segment, t_deep), deepest_at(segment, t));
      ++with_deeper_sample;
      ++k;
    }
  }
  EXPECT_GE(with_deeper_sample, 1) << "the seed's sweep through the post should deepen along some segment";
}

// A failed Ceres subproblem predicts nothing: the solver treats it like no predicted improvement, but counts
// it and names it in the convergence message, so that it cannot read as a converged solve. A NaN goal
// makes every subproblem's initial cost non-finite.
TEST_F(SqpSolverTest, FailedSubproblemsAreCountedAndNamed) {
  SqpSolver solver(*world_, problem_, sqp_, "");
  GraspTarget broken = target_;
  broken.T_world_grasp.position.x() = std::nan("");
  solver.Init(broken, seed_);
  const SolveSummary s = solver.SolveUntilStagnation();
  EXPECT_EQ(s.termination, "converged");
  EXPECT_GE(s.statistics.subproblem_failures, 1);
  EXPECT_EQ(s.statistics.subproblem_failures, s.statistics.subproblem_solves);
  EXPECT_EQ(s.statistics.accepted_steps + s.statistics.rejected_steps, 0);
  EXPECT_NE(s.message.find("the Ceres subproblem failed ("), std::string::npos) << s.message;
  EXPECT_EQ(s.message, solver.convergence_message());
}

TEST_F(SqpSolverTest, Deterministic) {
  SqpSolver a(*world_, problem_, sqp_, ""), b(*world_, problem_, sqp_, "");
  a.Init(target_, seed_);
  b.Init(target_, seed_);
  a.SolveUntilStagnation();
  b.SolveUntilStagnation();
  ASSERT_EQ(a.trajectory().size(), b.trajectory().size());
  for (size_t i = 0; i < a.trajectory().size(); ++i) EXPECT_EQ(a.trajectory()[i], b.trajectory()[i]);
  EXPECT_EQ(a.merit(), b.merit());
}

TEST_F(SqpSolverTest, PoseResidualJacobianMatchesFiniteDifferences) {
  Kinematics kin(*world_);
  const int site = world_->FrameSite(RightArm().grasp_frame);
  const JointVector q = OfferConfiguration(RightArm());
  kin.SetConfiguration(q);
  const PoseResidualJacobian J = ComputePoseResidualJacobian(kin.FramePose(site), kin.Jacobian(site));
  for (int c = 0; c < kDof; ++c) {
    const double h = 1e-6;
    const auto [rp, rm] = testing::AtPlusMinus(q, c, h, [&](const JointVector& x) {
      kin.SetConfiguration(x);
      return ComputePoseResidual(kin.FramePose(site), target_.T_world_standoff);
    });
    EXPECT_LT(((rp - rm) / (2 * h) - J.col(c)).norm(), 1e-6) << "column " << c;
  }
}

// Eq. 7 itself is checked against FK and the collision query in candidate_scoring_test.
TEST_F(SqpSolverTest, GoalCostVanishesAtTheGoal) {
  TrajectoryEvaluator ev(*world_, problem_, "");
  const MeritTerms t = ev.Evaluate(seed_, target_);
  EXPECT_GE(t.violation_l1, t.violation_l2);
  EXPECT_GT(t.violation_l2, 0.0);
  EXPECT_NEAR(t.cost.goal, 0.0, 1e-12);  // the seed ends exactly at the goal's configuration
}

TEST(SqpOptions, ValidateRejectsNonsense) {
  SqpOptions o;
  EXPECT_EQ(o.Validate(), "");
  o.trust_shrink_ratio = 1.5;
  EXPECT_NE(o.Validate(), "");
  o = SqpOptions{};
  o.subproblem_line_search = "golden";
  EXPECT_NE(o.Validate(), "");
  for (const char* kind : {"bisection", "quadratic", "cubic"}) {
    o.subproblem_line_search = kind;
    EXPECT_EQ(o.Validate(), "") << kind;
  }
  o = SqpOptions{};
  o.subproblem_initial_radius = 0.0;
  EXPECT_NE(o.Validate(), "");
  o.subproblem_initial_radius = 1e17;
  EXPECT_NE(o.Validate(), "");
  o = SqpOptions{};
  o.subproblem_function_tolerance = 1.0;
  EXPECT_NE(o.Validate(), "");
  o.subproblem_function_tolerance = -1e-3;
  EXPECT_NE(o.Validate(), "");
  o = SqpOptions{};
  o.subproblem_line_search_iterations = -1;
  EXPECT_NE(o.Validate(), "");
  o.subproblem_line_search_iterations = 101;
  EXPECT_NE(o.Validate(), "");
  o.subproblem_line_search_iterations = 0;
  EXPECT_EQ(o.Validate(), "");
  ProblemOptions p;
  EXPECT_EQ(p.Validate(), "");
  p.num_waypoints = 2;
  EXPECT_NE(p.Validate(), "");
}

}  // namespace
}  // namespace switchopt
