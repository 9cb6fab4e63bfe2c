// Pose IK (sim/pose_ik.h), grasp IK (planner/grasp/grasp_ik.h) and the per-trial IK cache.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <random>

#include "planner/grasp/grasp_generator.h"
#include "planner/grasp/ik_cache.h"
#include "sim/pose_ik.h"
#include "models/pose_math.h"
#include "tests/test_scene.h"

namespace switchopt {
namespace {

constexpr double kPositionTol = 1e-3, kOrientationTol = 0.00872665;

class IkTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One box within easy reach of the right arm, one obstacle box, the table.
    const std::string bodies =
        "<body name='box' pos='0.55 -0.20 0.80'><freejoint/>"
        "<geom name='box/box' type='box' size='0.025 0.05 0.05' mass='0.3' euler='0 0 0.3'/></body>"
        "<body name='other' pos='0.60 0.05 0.80'><freejoint/>"
        "<geom name='other/can' type='cylinder' size='0.03 0.05' mass='0.3'/></body>";
    world_ = new World(LoadRobotDescription(DefaultUrdfPath()), testing::WriteTestScene("ik", bodies));
    GraspGeneratorOptions o;
    o.count = 60;
    grasps_ = new GraspSet(GenerateGrasps(*world_, "box", o));
  }
  static void TearDownTestSuite() {
    delete grasps_;
    delete world_;
  }
  static JointVector RandomConfiguration(std::mt19937_64& rng) {
    JointVector q = StartConfiguration(RightArm());
    for (int i = 0; i < kArmDof; ++i)
      q[i] = std::uniform_real_distribution<>(world_->lower_limits()[i], world_->upper_limits()[i])(rng);
    return q;
  }
  static World* world_;
  static GraspSet* grasps_;
};
World* IkTest::world_ = nullptr;
GraspSet* IkTest::grasps_ = nullptr;

Pose Fk(const World& world, const JointVector& q) {
  Kinematics kin(world);
  kin.SetConfiguration(q);
  return kin.FramePose(world.FrameSite(RightArm().grasp_frame));
}

void ExpectWithinLimits(const World& world, const JointVector& q) {
  for (int i = 0; i < kDof; ++i) {
    EXPECT_GE(q[i], world.lower_limits()[i] - 1e-12) << "joint " << i;
    EXPECT_LE(q[i], world.upper_limits()[i] + 1e-12) << "joint " << i;
  }
}

TEST_F(IkTest, RoundTripOnRandomReachableTargets) {
  IkOptions o;
  o.check_collisions = false;
  o.seeds = 20;
  GraspIk solver(*world_, CollisionMargins{}, "", o);
  std::mt19937_64 rng(11);
  int reachable = 0;
  const int n = 100;
  for (int k = 0; k < n; ++k) {
    const Pose T = Fk(*world_, RandomConfiguration(rng));
    EXPECT_FALSE(solver.OutOfReach(T)) << "the reach bound must be conservative";
    const IkSolution s = solver.SolveGrasp(T, T, 0.04, k);
    if (!s.reachable) continue;
    ++reachable;
    const PoseError e = PoseErrorOf(Fk(*world_, s.q_grasp), T);
    EXPECT_LE(e.position_m, kPositionTol);
    EXPECT_LE(e.orientation_rad, kOrientationTol);
    EXPECT_LE(s.position_error_m, kPositionTol);
    ExpectWithinLimits(*world_, s.q_grasp);
    EXPECT_DOUBLE_EQ(s.q_grasp[kFingerIndex0], 0.02);
  }
  // Every target is reachable by construction; local IK from 20 seeds may still miss a rare one.
  EXPECT_GE(reachable, 97) << "of " << n;
}

// "Fast" by effort, not by the clock: a target beyond the reach bound costs no iteration at all, and one
// within it but unreachable costs each seed only until its error stalls, far below max_iterations.
TEST_F(IkTest, UnreachableTargetsFailFast) {
  GraspIk solver(*world_, CollisionMargins{}, "box", {});
  Pose far = grasps_->WorldGrasp(0);
  far.position += Eigen::Vector3d(2.0, 0, 0);
  EXPECT_TRUE(solver.OutOfReach(far));
  IkSolution s = solver.SolveGrasp(far, StandoffPose(far, kDefaultStandoffM), 0.05, 1);
  EXPECT_FALSE(s.reachable);
  EXPECT_EQ(s.failure, "out of reach of the arm");  // the reach test answered before any seed ran
  // Within the reach bound but behind the robot's back, pointing at it: only the seeds' effort bounds it.
  const Pose behind = MakePose(Eigen::Vector3d(-0.45, -0.1, 0.5), Eigen::Quaterniond::Identity());
  ASSERT_FALSE(solver.OutOfReach(behind));
  s = solver.SolveGrasp(behind, StandoffPose(behind, kDefaultStandoffM), 0.05, 2);
  EXPECT_FALSE(s.reachable);
  EXPECT_EQ(s.failure, "no grasp IK solution within tolerances from " + std::to_string(solver.options().seeds) + " seeds");
  const GraspIk::PoseResult from_start = solver.SolvePose(behind, world_->start_configuration());
  EXPECT_FALSE(from_start.converged);
  EXPECT_LE(from_start.iterations, 2 * solver.options().stall_window) << "the stall rule should give up early";
}

// The reach test uses the frame's orientation: the wrist centre (arm_7's origin) sits at a fixed offset
// from the grasping frame, so a frame pointing away from the shoulder (wrist beyond it) is out of reach
// nearer than one pointing at the shoulder (wrist short of it), by twice that offset. A position-only test
// (the frame's reach) finds both at the same distance. Soundness is RoundTripOnRandomReachableTargets'.
TEST_F(IkTest, ReachTestPlacesTheWristFromTheFrameOrientation) {
  GraspIk solver(*world_, CollisionMargins{}, "", {});
  Kinematics kin(*world_);
  kin.SetConfiguration(world_->start_configuration());
  const mjModel* m = world_->model();
  const auto origin = [&](const char* body) { return Eigen::Vector3d(kin.data()->xpos + 3 * mj_name2id(m, mjOBJ_BODY, body)); };
  const Pose T0 = kin.FramePose(world_->FrameSite(RightArm().grasp_frame));
  const Eigen::Vector3d offset = T0.rotation.conjugate() * (origin("arm_right_7_link") - T0.position);
  ASSERT_GT(offset.norm(), 0.1) << "arm_7's origin should be the gripper's length from the frame";
  const Eigen::Vector3d shoulder = origin("arm_right_1_link");
  const Eigen::Vector3d u = Eigen::Vector3d(1, -0.5, 0).normalized();  // forward and to the right arm's side
  // First distance from the shoulder along u at which the frame, its wrist offset along +u or -u, is out of reach.
  const auto first_out = [&](double sign) {
    const Eigen::Quaterniond R = Eigen::Quaterniond::FromTwoVectors(offset, sign * u);
    for (double d = 0.3; d < 2.0; d += 0.002)
      if (solver.OutOfReach(MakePose(shoulder + d * u, R))) return d;
    return 2.0;
  };
  const double pointing_away = first_out(+1), pointing_back = first_out(-1);
  EXPECT_LT(pointing_away, 1.2);
  EXPECT_NEAR(pointing_back - pointing_away, 2 * offset.norm(), 0.03);
}

TEST_F(IkTest, GraspSolutionsMatchPosesFingersAndAreCollisionFree) {
  const CollisionMargins margins;
  IkCache cache(*world_, *grasps_, margins, {}, 5);
  const CollisionQuery query(*world_, margins, "box");
  Kinematics kin(*world_);
  int reachable = 0;
  for (int i = 0; i < cache.size(); ++i) {
    const IkSolution& s = cache.Get(i);
    if (!s.reachable) {
      EXPECT_FALSE(s.failure.empty());
      continue;
    }
    ++reachable;
    for (const auto& [q, T, finger] : {std::tuple{s.q_grasp, grasps_->WorldGrasp(i), 0.5 * grasps_->grasps[i].opening_m},
                                       std::tuple{s.q_standoff, grasps_->WorldStandoff(i), 0.0}}) {
      const PoseError e = PoseErrorOf(Fk(*world_, q), T);
      EXPECT_LE(e.position_m, kPositionTol);
      EXPECT_LE(e.orientation_rad, kOrientationTol);
      EXPECT_DOUBLE_EQ(q[kFingerIndex0], finger);
      EXPECT_DOUBLE_EQ(q[kFingerIndex0 + 1], finger);
      ExpectWithinLimits(*world_, q);
      kin.SetConfiguration(q);
      for (const ContactPair& p : query.Query(kin, false)) EXPECT_LE(p.violation_m(), 0.0) << "candidate " << i;
    }
    EXPECT_LT((s.q_grasp - s.q_standoff).head<kArmDof>().norm(), IkOptions{}.max_standoff_distance);
  }
  EXPECT_EQ(cache.computed(), cache.size());
  EXPECT_GE(reachable, 5) << "a box in front of the right arm must be graspable";
}

TEST_F(IkTest, CacheResultsDoNotDependOnOrderOrThreads) {
  const CollisionMargins margins;
  IkCache forward(*world_, *grasps_, margins, {}, 9), backward(*world_, *grasps_, margins, {}, 9),
      parallel(*world_, *grasps_, margins, {}, 9), other_seed(*world_, *grasps_, margins, {}, 10);
  std::vector<int> all;
  for (int i = 0; i < forward.size(); ++i) all.push_back(i);
  WorkerPool pool(2);
  parallel.Prefetch(all, pool, 2);
  EXPECT_EQ(parallel.computed(), parallel.size());
  EXPECT_GT(parallel.ms(), 0.0);
  const double prefetched_ms = parallel.ms();
  for (int i = forward.size() - 1; i >= 0; --i) backward.Get(i);
  EXPECT_EQ(forward.computed(), 0);
  EXPECT_EQ(forward.ms(), 0.0);
  for (int i : all) {
    const IkSolution &a = forward.Get(i), &b = backward.Get(i), &c = parallel.Get(i);
    EXPECT_EQ(a.reachable, b.reachable);
    EXPECT_EQ(a.reachable, c.reachable);
    EXPECT_EQ(a.q_grasp, b.q_grasp);
    EXPECT_EQ(a.q_grasp, c.q_grasp);
    EXPECT_EQ(a.q_standoff, c.q_standoff);
  }
  EXPECT_EQ(forward.computed(), forward.size());
  EXPECT_GT(forward.ms(), 0.0);
  EXPECT_EQ(parallel.ms(), prefetched_ms) << "cached results cost no IK time";
  EXPECT_THROW(forward.Get(forward.size()), std::out_of_range);
  (void)other_seed;
}

// What the executor's lift relies on: rows stacked into a Step are honoured. At a solved pose the pose rows
// ask for no motion, so a clearance-like row asking the elbow (joint 4) for +0.05 rad moves it by that much
// (the arm is redundant: 8 joints against 6 pose rows) while the other joints hold the frame to first order; without
// the row the step stays where it is. A joint pinned at its limit is not pushed past it.
TEST_F(IkTest, StepHonoursStackedRows) {
  PoseIk ik(*world_);
  JointVector q = StartConfiguration(RightArm());
  q.head<kArmDof>() = 0.5 * (world_->lower_limits() + world_->upper_limits()).head<kArmDof>();
  const Pose T = Fk(*world_, q);
  const StackedRows none{Eigen::Matrix<double, 0, kArmDof>(), Eigen::VectorXd()};
  EXPECT_LT((ik.Step(q, T, none) - q).norm(), 1e-9);

  constexpr int kElbow = 4;
  StackedRows push{Eigen::Matrix<double, 1, kArmDof>::Zero(), Eigen::VectorXd::Constant(1, 0.05)};
  push.G(0, kElbow) = 1.0;
  const JointVector moved = ik.Step(q, T, push);
  EXPECT_NEAR(moved[kElbow] - q[kElbow], 0.05, 1e-3);
  JointVector elbow_only = q;  // the same elbow motion with no other joint compensating
  elbow_only[kElbow] = moved[kElbow];
  EXPECT_LT(PoseErrorOf(Fk(*world_, moved), T).position_m, 0.5 * PoseErrorOf(Fk(*world_, elbow_only), T).position_m)
      << "the pose rows must still hold the frame (to first order)";
  EXPECT_EQ(moved.tail<kDof - kArmDof>(), q.tail<kDof - kArmDof>()) << "fingers are not solved for";

  JointVector top = q;
  top[kTorsoIndex] = world_->upper_limits()[kTorsoIndex];
  StackedRows up{Eigen::Matrix<double, 1, kArmDof>::Zero(), Eigen::VectorXd::Constant(1, 0.05)};
  up.G(0, kTorsoIndex) = 1.0;
  EXPECT_EQ(ik.Step(top, Fk(*world_, top), up)[kTorsoIndex], world_->upper_limits()[kTorsoIndex]);

  const StackedRows mismatched{Eigen::Matrix<double, 2, kArmDof>::Zero(), Eigen::VectorXd::Zero(1)};
  EXPECT_THROW(ik.Step(q, T, mismatched), std::invalid_argument);
}

TEST(IkOptionsTest, ValidateRejectsBadValues) {
  EXPECT_EQ(IkOptions{}.Validate(), "");
  IkOptions o;
  o.seeds = 0;
  EXPECT_NE(o.Validate(), "");
  o = {};
  o.position_tolerance_m = -1;
  EXPECT_NE(o.Validate(), "");
  o = {};
  o.orientation_weight_m_per_rad = std::nan("");
  EXPECT_NE(o.Validate(), "");
}

}  // namespace
}  // namespace switchopt
