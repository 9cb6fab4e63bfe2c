// The OMPL peers: their validity rule against the success check, the transit planner (RRTConnect or ABIT* +
// PathSimplifier), the three OMPL methods end to end in a trial, path resampling and fitting, and the path
// metrics every method reports, against hand-computed values.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include "planner/grasp/ik_cache.h"
#include "planner/path/clearance_checker.h"
#include "planner/path/path_metrics.h"
#include "planner/path/path_resample.h"
#include "planner/ompl/transit_planner.h"
#include "planner/trial/trial.h"
#include "sim/executor.h"
#include "tests/shared_grasp_trials.h"
#include "tests/test_scene.h"

namespace switchopt {
namespace {

// The SQP test's post: the straight joint-space path from the start to the offer pose swings through it.
// The table is moved away (the forearm would rest on it at the offer pose).
class TransitTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string bodies =
        "<body name='post'><geom name='post/box' type='box' size='0.04 0.04 0.12' pos='0.45 -0.46 0.62'/></body>";
    world_ = new World(LoadRobotDescription(DefaultUrdfPath()), testing::WriteTestScene("ompl_post", bodies, 3.0));
    world_->SetQueryDistance(ProblemOptions{}.query_distance_m);
  }
  static void TearDownTestSuite() { delete world_; }
  static World* world_;
};
World* TransitTest::world_ = nullptr;

TEST_F(TransitTest, PlansAroundThePostWhereTheStraightPathCollides) {
  TransitPlanner planner(*world_, 0.0, "", 7);
  ClearanceChecker& checker = planner.checker();
  ASSERT_TRUE(checker.Clear(StartConfiguration(RightArm()), ClearancePhase::kTransit));
  ASSERT_TRUE(checker.Clear(OfferConfiguration(RightArm()), ClearancePhase::kTransit));
  ASSERT_FALSE(checker.SegmentClear(StartConfiguration(RightArm()), OfferConfiguration(RightArm()), ClearancePhase::kTransit));
  const TransitPlan plan = planner.Plan(StartConfiguration(RightArm()), {OfferConfiguration(RightArm())}, 30.0, 5.0);
  ASSERT_TRUE(plan.solved) << plan.status;
  EXPECT_EQ(plan.goal, 0);
  EXPECT_LT((plan.path.front() - StartConfiguration(RightArm())).norm(), 1e-12);
  EXPECT_LT((plan.path.back() - OfferConfiguration(RightArm())).norm(), 1e-12);
  EXPECT_TRUE(checker.PolylineClear(plan.path, ClearancePhase::kTransit));
  // What the trial's success check sees (penetration at the same resolution) agrees.
  TrajectoryEvaluator evaluator(*world_, ProblemOptions{}, "");
  EXPECT_TRUE(CheckPath(evaluator, plan.path).collision_free);
}

// Random in-limit configurations of the arm (fingers closed).
std::vector<JointVector> RandomConfigurations(const World& world, int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<JointVector> out;
  for (int n = 0; n < count; ++n) {
    JointVector q = StartConfiguration(RightArm());
    for (int i = 0; i < kArmDof; ++i)
      q[i] = std::uniform_real_distribution<>(world.lower_limits()[i], world.upper_limits()[i])(rng);
    out.push_back(q);
  }
  return out;
}

// The peers' validity at padding 0 is the success check's collision test: on random configurations the
// padded checker and CheckPath (no penetration) agree on every one; at 1 cm padding some that the success
// check accepts are rejected (what the old margin rule did to the peers).
TEST_F(TransitTest, PaddingZeroAcceptsExactlyWhatTheSuccessCheckAccepts) {
  ClearanceChecker zero(*world_, PeerPadding(0.0), PeerPadding(0.0), "");
  ClearanceChecker padded(*world_, PeerPadding(0.01), PeerPadding(0.01), "");
  TrajectoryEvaluator evaluator(*world_, ProblemOptions{}, "");
  int colliding = 0, rejected_by_padding = 0;
  for (const JointVector& q : RandomConfigurations(*world_, 300, 21)) {
    const bool success_check = CheckPath(evaluator, {q, q}).collision_free;
    EXPECT_EQ(zero.Clear(q, ClearancePhase::kTransit), success_check);
    EXPECT_EQ(zero.Clear(q, ClearancePhase::kApproach), success_check);
    colliding += !success_check;
    rejected_by_padding += success_check && !padded.Clear(q, ClearancePhase::kTransit);
  }
  EXPECT_GT(colliding, 10);  // the sample has both kinds
  EXPECT_GT(rejected_by_padding, 0);
}

// ABIT* on a goal set whose best path is the straight line to one goal while a nearer goal lies behind
// the post: the informed set around the nearer goal is a thin ellipsoid that uniform rejection sampling
// almost never hits. The planner still ends within its budget (an unlimited rejection sampler did not
// return for 90 s in a trial like this).
TEST_F(TransitTest, OptimalPlannerEndsInItsBudgetWhenTheStraightLineIsNearlyOptimal) {
  TransitPlanner planner(*world_, 0.0, "", 9);
  const JointVector start = StartConfiguration(RightArm()), behind = OfferConfiguration(RightArm());
  const double d = (behind - start).norm();
  // A clear straight line from the start, 2 % longer than the distance to the goal behind the post.
  JointVector open = start;
  std::mt19937_64 rng(5);
  for (int attempt = 0; attempt < 2000; ++attempt) {
    JointVector dir = JointVector::Zero();
    for (int i = 0; i < kArmDof; ++i) dir[i] = std::normal_distribution<>()(rng);
    const JointVector q = start + 1.02 * d * dir.normalized();
    if ((q.head<kArmDof>().array() >= world_->lower_limits().head<kArmDof>().array()).all() &&
        (q.head<kArmDof>().array() <= world_->upper_limits().head<kArmDof>().array()).all() &&
        planner.checker().SegmentClear(start, q, ClearancePhase::kTransit)) {
      open = q;
      break;
    }
  }
  ASSERT_NE(open, start);
  const auto t0 = std::chrono::steady_clock::now();
  const TransitPlan plan = planner.Plan(start, {behind, open}, 0.5, 0.2, TransitAlgorithm::kABITstar);
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(elapsed_s, 5.0);
  ASSERT_TRUE(plan.solved) << plan.status;
  EXPECT_LE(plan.cost, 1.02 * d + 1e-9);  // never worse than the straight line it can take
}

// A configuration whose arm is inside the post: an invalid goal.
JointVector ConfigurationInCollision(const World& world, ClearanceChecker& checker) {
  std::mt19937_64 rng(11);
  for (int attempt = 0; attempt < 100000; ++attempt) {
    JointVector q = StartConfiguration(RightArm());
    for (int i = 0; i < kArmDof; ++i)
      q[i] = std::uniform_real_distribution<>(world.lower_limits()[i], world.upper_limits()[i])(rng);
    if (!checker.Clear(q, ClearancePhase::kTransit)) return q;
  }
  throw std::runtime_error("no colliding configuration found");
}

TEST_F(TransitTest, GoalSetWithAnUnreachableCandidateEndsAtTheReachableOne) {
  TransitPlanner planner(*world_, 0.0, "", 3);
  const JointVector blocked = ConfigurationInCollision(*world_, planner.checker());
  const TransitPlan plan = planner.Plan(StartConfiguration(RightArm()), {blocked, OfferConfiguration(RightArm())}, 30.0, 5.0);
  ASSERT_TRUE(plan.solved) << plan.status;
  EXPECT_EQ(plan.goal, 1);
  EXPECT_LT((plan.path.back() - OfferConfiguration(RightArm())).norm(), 1e-12);
  EXPECT_TRUE(planner.checker().PolylineClear(plan.path, ClearancePhase::kTransit));
  // Alone, the unreachable goal gives no plan (OMPL skips invalid goals: nothing to connect to).
  EXPECT_FALSE(planner.Plan(StartConfiguration(RightArm()), {blocked}, 0.2, 0.1).solved);
}

TEST_F(TransitTest, SameSeedSamePathInAnyThread) {
  auto plan = [&](uint64_t seed) {
    TransitPlanner planner(*world_, 0.0, "", seed);
    return planner.Plan(StartConfiguration(RightArm()), {OfferConfiguration(RightArm())}, 30.0, 5.0);
  };
  const TransitPlan a = plan(5);
  TransitPlan b, c;
  std::thread tb([&] { b = plan(5); }), tc([&] { c = plan(6); });  // built concurrently, in other threads
  tb.join();
  tc.join();
  ASSERT_TRUE(a.solved && b.solved && c.solved);
  ASSERT_TRUE(a.simplify_converged && b.simplify_converged);
  EXPECT_EQ(a.path, b.path);
  EXPECT_NE(a.path, c.path);  // the seed matters: another seed grows other trees
}

// A trial on a table: the target box behind a wall the initial target's straight seed runs into.
class OmplTrialTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string bodies =
        "<body name='box' pos='0.55 -0.20 0.80'><freejoint/>"
        "<geom name='box/box' type='box' size='0.025 0.05 0.05' mass='0.3' euler='0 0 0.3'/></body>"
        "<body name='wall'><geom name='wall/box' type='box' size='0.01 0.12 0.08' pos='0.45 -0.30 0.83'/></body>";
    world_ = new World(LoadRobotDescription(DefaultUrdfPath()), testing::WriteTestScene("ompl_trial", bodies));
    world_->SetQueryDistance(ProblemOptions{}.query_distance_m);
    trials_ = new testing::SharedGraspTrials(*world_, Options("ompl", 0));
  }
  static void TearDownTestSuite() {
    delete trials_;
    delete world_;
  }
  // The suite's trials share one grasp set (tests/shared_grasp_trials.h).
  static TrialResult Run(const TrialOptions& o) { return trials_->Run(o); }
  static TrialOptions Options(const std::string& method, uint64_t seed) {
    TrialOptions o;
    o.object = "box";
    o.method = method;
    o.seed = seed;
    o.grasps = 30;
    o.threads = 1;
    o.ompl.goal_set_time_s = o.ompl.candidate_time_s = o.ompl.total_time_s = 30;  // never the limit here
    o.ompl.optimal_time_s = 0.5;  // ABIT* uses all of it
    o.ompl.simplify_time_s = 10;
    return o;
  }
  static World* world_;
  static testing::SharedGraspTrials* trials_;
};
World* OmplTrialTest::world_ = nullptr;
testing::SharedGraspTrials* OmplTrialTest::trials_ = nullptr;

// ABIT*'s answer is what it finds within its time budget, so it depends on the CPU it gets: in the sanitizer
// build (validity checks ~20x slower, two test processes on two cores) it failed this test's answer checks
// twice in CI (no exact solution within 0.5 s; then, with 4 s, a resampled path not clear). There it still
// runs (memory and undefined behaviour are checked) but its answer is judged in the Release pass only.
#ifdef SWITCHOPT_SANITIZER_BUILD
constexpr bool kJudgeAbitAnswer = false;
#else
constexpr bool kJudgeAbitAnswer = true;
#endif

TEST_F(OmplTrialTest, EveryPeerPlansPastTheWall) {
  for (const char* method : {"ompl", "ompl-sequential", "ompl-optimal"}) {
    TrialOptions o = Options(method, 2);
    // ABIT*'s answer differs from run to run (its budget, not its seed, ends it); at padding 0 its straight
    // transits can graze the table between the planner's samples and penetrate it at the success check's
    // (resample_clear false, README "The OMPL peers"); a 2 mm padding keeps this test about planning.
    if (std::string(method) == "ompl-optimal") o.ompl.padding_m = 0.002;
    const TrialResult r = Run(o);
    // The obstacle matters: the straight seed toward the initial target is not collision-free.
    TrajectoryEvaluator evaluator(*world_, ProblemOptions{}, "box");
    EXPECT_FALSE(CheckPath(evaluator, r.initial_trajectory).collision_free) << method;
    const bool judge_answer = kJudgeAbitAnswer || std::string(method) != "ompl-optimal";
    if (judge_answer) {
      EXPECT_EQ(r.termination, "solved") << method;
    }
    // SceneReplica's approach ignores the target, so its answer may touch it and fail the success check
    // (here a finger grazes the box); the goal-set peer keeps the target an obstacle throughout. ABIT*'s
    // answer is what it reached within 0.5 s of wall time, so its success check depends on the CPU it got:
    // under ctest -j2 one of four concurrent runs ended with a finger capsule in the table at segment 17
    // (2026-12-17). It is judged as planned here (solved, exact, simplified) and by the benchmarks.
    if (judge_answer && std::string(method) == "ompl") {
      EXPECT_TRUE(r.collision_free) << method << ": " << r.first_collision;
      EXPECT_TRUE(r.success) << method << " merit " << r.best_merit;
    }
    EXPECT_EQ(r.iterations, 0) << method;  // no SQP step, no repair
    ASSERT_EQ(r.trajectory.size(), 30u);
    EXPECT_EQ(r.trajectory.front(), StartConfiguration(RightArm()));
    EXPECT_GT(r.joint_path_length, 0);
    EXPECT_GT(r.cartesian_path_length_m, 0);
    EXPECT_GT(r.max_joint_jerk, 0);
    // How the answer was produced is on record.
    ASSERT_TRUE(r.ompl.has_value()) << method;
    EXPECT_EQ(r.ompl->planner, std::string(method) == "ompl-optimal" ? "ABITstar" : "RRTConnect");
    if (judge_answer) {
      EXPECT_EQ(r.ompl->status, "Exact solution") << method;
      EXPECT_TRUE(r.ompl->simplify_converged) << method;
      // ABIT*'s straight transits between its samples may graze the 2 mm padding once resampled (seen 1 in 4
      // runs on a loaded machine, its answer then still collision-free): RRTConnect's are judged.
      if (std::string(method) != "ompl-optimal") {
        EXPECT_TRUE(r.ompl->resample_clear) << method;
      }
    }
    EXPECT_GE(r.ompl->plans, 1) << method;
    EXPECT_GT(r.ompl->path_cost, 0) << method;
    if (std::string(method) == "ompl-sequential") {
      EXPECT_GE(r.ompl->approach_fraction, 0.9);
    }
  }
}

// One rule for standoffs: every standoff the IK accepts (the final-approach clearances, as for every
// method) is a valid goal state of the peers at every padding up to 2 mm.
TEST_F(OmplTrialTest, EveryStandoffTheIkAcceptsIsAValidGoal) {
  const TrialOptions o = Options("ompl", 0);
  const GraspSet& grasps = trials_->grasps();
  IkCache ik(*world_, grasps, o.problem.margins.FinalApproach(), o.ik, o.seed);
  int reachable = 0;
  for (double padding : {0.0, 0.001, 0.002}) {
    TransitPlanner planner(*world_, padding, "box", 1);
    for (size_t i = 0; i < grasps.grasps.size(); ++i) {
      const IkSolution& s = ik.Get(static_cast<int>(i));
      if (!s.reachable) continue;
      reachable += padding == 0.0;
      EXPECT_TRUE(planner.checker().Clear(s.q_standoff, ClearancePhase::kTransit)) << "candidate " << i << " padding " << padding;
    }
  }
  EXPECT_GT(reachable, 3);
}

// SceneReplica's approach: the Cartesian path ends on the grasp pose (fraction 1 here), its steps are
// straight in Cartesian space, and the answer's approach waypoints lie on that line.
TEST_F(OmplTrialTest, SequentialApproachIsAStraightCartesianLineToTheGrasp) {
  const TrialResult r = Run(Options("ompl-sequential", 2));
  ASSERT_TRUE(r.ompl.has_value());
  ASSERT_EQ(r.ompl->approach_fraction, 1.0);
  const GraspSet& grasps = trials_->grasps();
  int k = -1;
  for (size_t i = 0; i < grasps.grasps.size(); ++i)
    if (grasps.grasps[i].index == r.final_target) k = static_cast<int>(i);
  ASSERT_GE(k, 0);
  const Pose grasp = grasps.WorldGrasp(k), standoff = grasps.WorldStandoff(k);
  Kinematics kin(*world_);
  const int site = world_->FrameSite(world_->grasp_frame());
  const int sw = ProblemOptions{}.standoff_waypoint();
  for (size_t i = sw; i < r.trajectory.size(); ++i) {
    kin.SetConfiguration(r.trajectory[i]);
    const Eigen::Vector3d p = kin.FramePose(site).position;
    const Eigen::Vector3d axis = (grasp.position - standoff.position).normalized();
    const Eigen::Vector3d off_line = (p - standoff.position) - (p - standoff.position).dot(axis) * axis;
    EXPECT_LT(off_line.norm(), 2e-3) << "waypoint " << i;  // the pose IK's tolerance is 1 mm
  }
  kin.SetConfiguration(r.trajectory.back());
  EXPECT_LT((kin.FramePose(site).position - grasp.position).norm(), 2e-3);
}

TEST_F(OmplTrialTest, SameSeedSameTrial) {
  for (const char* method : {"ompl", "ompl-sequential"}) {
    const TrialResult a = Run(Options(method, 4));
    const TrialResult b = Run(Options(method, 4));
    EXPECT_EQ(a.final_target, b.final_target) << method;
    EXPECT_EQ(a.trajectory, b.trajectory) << method;
    EXPECT_EQ(a.best_merit, b.best_merit) << method;
  }
}

TEST(ResampleKeepingVertices, KeepsEveryVertexAndSpreadsTheRestByLength) {
  JointVector a = JointVector::Zero(), b = a, c = a;
  b[0] = 3.0;
  c[0] = 3.0, c[1] = 1.0;
  const std::vector<JointVector> out = ResampleKeepingVertices({a, b, c}, 10);
  ASSERT_EQ(out.size(), 10u);
  EXPECT_EQ(out.front(), a);
  EXPECT_EQ(out.back(), c);
  // 7 extra points over lengths 3 and 1: 5.25 and 1.75 -> 5 and 2 (largest remainder), so b is index 6.
  EXPECT_EQ(out[6], b);
  for (int i = 1; i < 6; ++i) EXPECT_NEAR(out[i][0], 0.5 * i, 1e-12);
  EXPECT_NEAR(out[7][1], 1.0 / 3, 1e-12);
  // More vertices than points: equal arc length, ends kept.
  const std::vector<JointVector> few = ResampleKeepingVertices({a, b, c}, 2);
  EXPECT_EQ(few.front(), a);
  EXPECT_EQ(few.back(), c);
  EXPECT_THROW(ResampleKeepingVertices({}, 5), std::invalid_argument);
}

TEST(TimedPathJerk, MatchesFiniteDifferencesOfTheVelocity) {
  JointVector a = StartConfiguration(RightArm()), b = a;
  b[2] += 0.8;
  TimingLimits limits;
  limits.max_velocity = JointVector::Constant(1.0);
  const TimedPath path({a, b}, limits);
  // Jerk at the start: the second difference of the velocity over a small step h (qd(0) = qd'(0) = 0).
  const double h = 1e-4 * path.duration_s();
  JointVector q, v1, v2;
  path.Sample(h, &q, &v1);
  path.Sample(2 * h, &q, &v2);
  const double jerk_fd = (v2[2] - 2 * v1[2]) / (h * h);  // v(h) ~ j h^2 / 2, v(2h) ~ 2 j h^2
  EXPECT_NEAR(path.MaxJerk(), jerk_fd, 2e-3 * path.MaxJerk());
}

// The jerk oracle: a segment timed by hand. The quintic s(u) = 10u^3 - 15u^4 + 6u^5 peaks at speed 15/8
// and acceleration 10/sqrt(3) (at u = 1/2 -+ sqrt(3)/6) per unit of Delta / T, Delta / T^2, and its third
// derivative 60 - 360u + 360u^2 peaks at 60 (u = 0, 1). With v = 1 rad/s, a = 2 rad/s^2 and
// Delta = 0.8 rad: T = max(15/8 * 0.8 / 1, sqrt(10/sqrt(3) * 0.8 / 2)) = max(1.5, 1.51967) s.
TEST(TimedPathJerk, MatchesAHandTimedSegment) {
  JointVector a = StartConfiguration(RightArm()), b = a;
  b[2] += 0.8;
  TimingLimits limits;
  limits.max_velocity = JointVector::Constant(1.0);
  limits.max_acceleration = 2.0;
  const double T = std::max(15.0 / 8.0 * 0.8, std::sqrt(10.0 / std::sqrt(3.0) * 0.8 / 2.0));
  const TimedPath path({a, b}, limits);
  EXPECT_NEAR(path.duration_s(), T, 1e-4);
  EXPECT_NEAR(path.MaxJerk(), 60.0 * 0.8 / (T * T * T), 1e-3);
  // Split in two equal halves, each acceleration-bound: T' = T / sqrt(2), jerk 60 (0.4) / T'^3 = 2^0.5 x.
  JointVector mid = a;
  mid[2] += 0.4;
  const TimedPath halves({a, mid, b}, limits);
  EXPECT_NEAR(halves.MaxJerk(), std::sqrt(2.0) * path.MaxJerk(), 1e-3);
}

// The turning angle: a right angle is pi/2 however the legs are cut, a straight line 0, a reversal pi.
TEST(JointTurning, IsTheSumOfCornerAnglesWhateverTheSpacing) {
  JointVector a = JointVector::Zero(), b = a, c = a, m = a;
  b[0] = 1.0;
  c[0] = 1.0, c[1] = 1.0;
  m[0] = 0.3;
  EXPECT_NEAR(JointTurning({a, b, c}), M_PI / 2, 1e-12);
  EXPECT_NEAR(JointTurning({a, m, b, b, c}), M_PI / 2, 1e-12);  // a split leg and a repeated waypoint
  EXPECT_NEAR(JointTurning(ResampleKeepingVertices({a, b, c}, 30)), M_PI / 2, 1e-9);
  EXPECT_NEAR(JointTurning({a, m, b}), 0.0, 1e-12);
  EXPECT_NEAR(JointTurning({a, m, m, b}), 0.0, 1e-12);  // a stop on a straight line is no turn
  EXPECT_NEAR(JointTurning({a, b, a}), M_PI, 1e-12);
}

TEST_F(TransitTest, PathMetricsOfAStraightSegment) {
  JointVector b = StartConfiguration(RightArm());
  b[0] += 0.1;  // torso up 10 cm: the grasping frame rises 10 cm in a straight line
  const PathMetrics m = MeasurePath(*world_, {StartConfiguration(RightArm()), b});
  EXPECT_NEAR(m.joint_length, 0.1, 1e-12);
  EXPECT_NEAR(m.cartesian_length_m, 0.1, 1e-9);
  EXPECT_EQ(m.joint_turning_rad, 0.0);
  EXPECT_GT(m.max_joint_jerk, 0.0);
  EXPECT_EQ(MeasurePath(*world_, {b, b}).max_joint_jerk, 0.0);
  // Cut into 5 waypoints the path is the same, its turning too; the stop-and-go peak jerk is not.
  const std::vector<JointVector> cut = ResampleKeepingVertices({StartConfiguration(RightArm()), b}, 5);
  const PathMetrics mc = MeasurePath(*world_, cut);
  EXPECT_NEAR(mc.joint_length, 0.1, 1e-12);
  EXPECT_NEAR(mc.joint_turning_rad, 0.0, 1e-6);
  EXPECT_GT(mc.max_joint_jerk, 2.0 * m.max_joint_jerk);
}

// Fitting a planned path onto fewer waypoints: a densely cut plan around the post fits on its own corners
// (vertex_subset, clear); on 2 waypoints only the straight line is left (corner_cut), which collides, and
// the fit says so.
TEST_F(TransitTest, FittingKeepsTheCheckedCornersOrSaysItCutThem) {
  // 2 mm padding: at 0 the simplified path grazes the post, and resampled segments, sampled at other
  // points than the planner's, can find that graze penetrating (the fit reports it: not clear).
  TransitPlanner planner(*world_, 0.002, "", 7);
  const TransitPlan plan = planner.Plan(StartConfiguration(RightArm()), {OfferConfiguration(RightArm())}, 30.0, 5.0);
  ASSERT_TRUE(plan.solved);
  ASSERT_GE(plan.path.size(), 3u);
  std::vector<JointVector> dense = {plan.path.front()};
  for (size_t i = 0; i + 1 < plan.path.size(); ++i) {
    for (int k = 1; k < 10; ++k) dense.push_back(plan.path[i] + (k / 10.0) * (plan.path[i + 1] - plan.path[i]));
    dense.push_back(plan.path[i + 1]);
  }
  const int corners = static_cast<int>(plan.path.size());
  const FittedPath fit = FitToWaypoints(dense, corners + 4, planner.checker(), ClearancePhase::kTransit);
  EXPECT_EQ(fit.how, "vertex_subset");
  EXPECT_TRUE(fit.clear);
  ASSERT_EQ(fit.waypoints.size(), static_cast<size_t>(corners + 4));
  EXPECT_EQ(fit.waypoints.front(), plan.path.front());
  EXPECT_EQ(fit.waypoints.back(), plan.path.back());
  const FittedPath cut = FitToWaypoints(dense, 2, planner.checker(), ClearancePhase::kTransit);
  EXPECT_EQ(cut.how, "corner_cut");
  EXPECT_FALSE(cut.clear);  // start -> offer straight through the post
  const FittedPath kept = FitToWaypoints(plan.path, 20, planner.checker(), ClearancePhase::kTransit);
  EXPECT_EQ(kept.how, "every_vertex");
  EXPECT_TRUE(kept.clear);
}

}  // namespace
}  // namespace switchopt
