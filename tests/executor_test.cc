// Physics execution (sim/executor.h) on scene 10: a hand-made tilted grasp of the tomato soup can lifts
// it, a plan through the table reports a collision, the robot holds still at the start configuration,
// and the time parameterization respects the velocity limits.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <sstream>
#include <memory>

#include "sim/executor.h"
#include "sim/grasp_run.h"
#include "sim/kinematics.h"
#include "sim/pick_and_place.h"
#include "sim/physics_session.h"
#include "sim/trajectory_timing.h"
#include "tests/grasp_fixture.h"

namespace switchopt {
namespace {

using testing::CanPlan;
using testing::kCan;
using testing::kOpeningM;
using testing::SolveIk;
using testing::Via;

class ExecutorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { world_ = World::Load(10).release(); }
  static void TearDownTestSuite() { delete world_; }

  static World* world_;
};
World* ExecutorTest::world_ = nullptr;

TEST_F(ExecutorTest, HandMadeGraspLiftsTheCan) {
  const ExecutionResult r = ExecuteGrasp(*world_, CanPlan(*world_), kCan, kOpeningM);
  for (const std::string& c : r.collisions) ADD_FAILURE() << "collision " << c;
  EXPECT_TRUE(r.success) << r.failure_reason;
  EXPECT_FALSE(r.collision);
  EXPECT_GE(r.object_height_gain_m, 0.05);
  // The hand rises 0.10 m; the can follows it closely (no slip), and is not thrown.
  EXPECT_GE(r.object_height_gain_m, 0.085);
  EXPECT_LE(r.object_height_gain_m, 0.105);
  EXPECT_TRUE(r.object_between_fingers);
  EXPECT_GE(r.finger_object_contacts_after_close, 2);
  EXPECT_LT(r.max_joint_tracking_error, 0.05);
  EXPECT_LT(r.max_cartesian_tracking_error_m, 0.02);
  // Frames at 10 fps over the whole execution, each with the full qpos.
  ASSERT_GT(r.frames.size(), 10u);
  EXPECT_EQ(r.frames.front().phase, "approach");
  EXPECT_EQ(r.frames.back().phase, "hold");
  EXPECT_EQ(r.frames.back().qpos.size(), static_cast<size_t>(world_->model()->nq));
  EXPECT_NEAR(r.frames.back().t_s, r.sim_time_s, 1e-9);
  EXPECT_GT(r.real_time_factor, 0.0);
  std::printf("grasp: sim %.2f s, wall %.2f s, RTF %.1f, gain %.3f m, joint err %.4f, cart err %.4f m, %d contacts\n",
              r.sim_time_s, r.wall_time_s, r.real_time_factor, r.object_height_gain_m, r.max_joint_tracking_error,
              r.max_cartesian_tracking_error_m, r.finger_object_contacts_after_close);
}

TEST_F(ExecutorTest, PlanThroughTheTableReportsCollision) {
  // From the raised pose straight down through the table top (surface z = 0.75) near its front edge.
  const Eigen::Matrix3d down = (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY())).toRotationMatrix();
  const JointVector above = SolveIk(*world_, {0.45, -0.38, 0.95}, down, Via());
  const JointVector inside = SolveIk(*world_, {0.45, -0.38, 0.62}, down, above);
  ExecutionOptions options;
  options.hold_duration_s = 0.2;
  const ExecutionResult r = ExecuteGrasp(*world_, {Via(), above, inside}, kCan, 0.0, options);
  EXPECT_TRUE(r.collision);
  EXPECT_FALSE(r.success);
  ASSERT_FALSE(r.collisions.empty());
  EXPECT_NE(r.collisions[0].find("table/top"), std::string::npos) << r.collisions[0];
  EXPECT_NE(r.collisions[0].find("(approach)"), std::string::npos) << r.collisions[0];
  EXPECT_NE(r.failure_reason.find("collision"), std::string::npos) << r.failure_reason;
}

TEST_F(ExecutorTest, RobotHoldsStillAtStart) {
  for (bool gravity_compensation : {true, false}) {
    PhysicsSession session(*world_, 0.002, gravity_compensation);
    const JointVector q0 = session.PlannedPositions();
    session.SetPlannedReference(q0, JointVector::Zero());
    double max_drift = 0;
    while (session.time_s() < 2.0) {
      session.Step();
      max_drift = std::max(max_drift, (session.PlannedPositions() - q0).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(max_drift, 1e-2) << "gravity_compensation " << gravity_compensation;
    if (gravity_compensation) {
      EXPECT_LT(max_drift, 1e-4);  // ideal compensation: nothing left to sag
    }
  }
}

TEST(TrajectoryTimingTest, RespectsVelocityLimitsAndPassesThroughWaypoints) {
  TimingLimits limits;
  limits.max_velocity = JointVector::Constant(1.0);
  limits.max_velocity[0] = 0.05;
  limits.max_acceleration = 100.0;
  JointVector a = JointVector::Zero(), b = a, c = a;
  b[0] = 0.1;  // the slow joint decides: 1.875 * 0.1 / 0.05 = 3.75 s
  c = b;
  c[3] = -0.5;  // 1.875 * 0.5 / 1 = 0.9375 s
  const TimedPath path({a, b, b, c}, limits);
  ASSERT_EQ(path.knot_times_s().size(), 4u);
  EXPECT_NEAR(path.knot_times_s()[1], 3.75, 1e-9);
  EXPECT_NEAR(path.knot_times_s()[2], 3.75, 1e-9);  // repeated waypoint: no time
  EXPECT_NEAR(path.duration_s(), 3.75 + 0.9375, 1e-9);
  JointVector q, qd;
  double peak = 0;
  for (double t = 0; t <= path.duration_s(); t += 1e-3) {
    path.Sample(t, &q, &qd);
    for (int i = 0; i < kDof; ++i) EXPECT_LE(std::abs(qd[i]), limits.max_velocity[i] * (1 + 1e-6));
    peak = std::max(peak, std::abs(qd[0]));
  }
  EXPECT_NEAR(peak, 0.05, 1e-4);  // the limit is reached, not just respected
  path.Sample(3.75, &q, &qd);
  EXPECT_TRUE(q.isApprox(b));
  path.Sample(1e9, &q, &qd);
  EXPECT_TRUE(q.isApprox(c));
  EXPECT_TRUE(qd.isZero());
}

TEST(ExecutionOptionsTest, ValidateNamesTheBadField) {
  EXPECT_EQ(ExecutionOptions{}.Validate(), "");
  ExecutionOptions o;
  o.close_force_n = 20;
  EXPECT_NE(o.Validate().find("close_force_n"), std::string::npos);
  o = {};
  o.velocity_scale = 0;
  EXPECT_NE(o.Validate().find("velocity_scale"), std::string::npos);
}

TEST_F(ExecutorTest, FinalApproachIsThePlansTailNearTheGrasp) {
  Eigen::Vector3d grasp;
  const std::vector<JointVector> plan = CanPlan(*world_, &grasp);  // via, standoff 0.10 m back, grasp
  std::vector<JointVector> path = {world_->start_configuration()};
  path.insert(path.end(), plan.begin(), plan.end());
  Kinematics kin(*world_);
  auto distance = [&](int i) {
    kin.SetConfiguration(path[i]);
    return (kin.FramePose(world_->FrameSite(world_->grasp_frame())).position - grasp).norm();
  };
  const double standoff = distance(2), via = distance(1), start = distance(0);
  EXPECT_NEAR(standoff, 0.10, 0.002);
  ASSERT_GT(via, 0.13);
  ASSERT_LT(start, via);  // the start is nearer the grasp than the via
  EXPECT_EQ(FinalApproachStart(*world_, path, 0.0), 3);              // off: only the grasp itself
  EXPECT_EQ(FinalApproachStart(*world_, path, standoff - 1e-3), 3);  // the standoff just outside
  EXPECT_EQ(FinalApproachStart(*world_, path, standoff + 1e-3), 2);  // standoff and grasp
  EXPECT_EQ(FinalApproachStart(*world_, path, 0.12), 2);             // the physics sequences' distance
  EXPECT_EQ(FinalApproachStart(*world_, path, via - 1e-3), 2);      // the via is farther
  EXPECT_EQ(FinalApproachStart(*world_, path, start + 1e-3), 2);     // the start is near, but the via is not
  EXPECT_EQ(FinalApproachStart(*world_, path, via + 1e-3), 0);       // everything
  EXPECT_THROW(FinalApproachStart(*world_, {}, 0.1), std::invalid_argument);
}

TEST_F(ExecutorTest, SlowFinalApproachTakesItsOwnTimeAndStillLiftsTheCan) {
  ExecutionOptions fast;
  fast.hold_duration_s = 0.5;
  ExecutionOptions slow = fast;
  slow.final_approach_distance_m = 0.12;
  slow.final_approach_speed = 0.3;
  const std::vector<JointVector> plan = CanPlan(*world_);
  const ExecutionResult a = ExecuteGrasp(*world_, plan, kCan, kOpeningM, fast);
  const ExecutionResult b = ExecuteGrasp(*world_, plan, kCan, kOpeningM, slow);
  EXPECT_TRUE(a.success) << a.failure_reason;
  EXPECT_TRUE(b.success) << b.failure_reason;
  // Only the standoff-to-grasp segment is timed anew: at 0.3 of the velocity and acceleration limits. The
  // transit then ends at rest at the standoff, which the whole-path timing does too (rest-to-rest segments).
  TimingLimits limits = ExecutionTimingLimits(*world_, fast);
  const double segment_fast = TimedPath({plan[1], plan[2]}, limits).duration_s();
  limits.max_velocity *= 0.3;
  limits.max_acceleration *= 0.3;
  const double segment_slow = TimedPath({plan[1], plan[2]}, limits).duration_s();
  EXPECT_GT(segment_slow, 1.5 * segment_fast);
  EXPECT_NEAR(b.sim_time_s - a.sim_time_s, segment_slow - segment_fast, 0.01);
  ExecutionOptions bad;
  bad.final_approach_speed = 0.0;
  EXPECT_NE(bad.Validate().find("final_approach_speed"), std::string::npos);
  bad = ExecutionOptions();
  bad.final_approach_distance_m = -1;
  EXPECT_NE(bad.Validate().find("final_approach_distance_m"), std::string::npos);
}

TEST_F(ExecutorTest, RejectsBadInput) {
  EXPECT_THROW(ExecuteGrasp(*world_, {}, kCan, 0.08), std::invalid_argument);
  EXPECT_THROW(ExecuteGrasp(*world_, {Via()}, "no_such_object", 0.08), std::invalid_argument);
  EXPECT_THROW(ExecuteGrasp(*world_, {Via()}, kCan, 0.2), std::invalid_argument);
}

}  // namespace
}  // namespace switchopt

namespace switchopt {
namespace {

// How far (m) scene 65's 16 g marker sinks into the table when pressed straight down with force_n for
// 0.5 s (10 N: one finger's whole squeeze, the worst case); `timeconst_s` > 0 stiffens the object contacts.
double MarkerSink(double timeconst_s, double force_n) {
  const std::unique_ptr<World> world = World::Load(65);
  PhysicsSession session(*world, 0.002, true);
  if (timeconst_s > 0) session.SetContactTimeConstant(timeconst_s);
  const int body = world->ObjectBody("040_large_marker");
  mjData* d = const_cast<mjData*>(session.data());  // the test pushes the body like a finger would
  const int z = session.model()->jnt_qposadr[session.model()->body_jntadr[body]] + 2;
  const double z0 = d->qpos[z];
  d->xfrc_applied[6 * body + 2] = -force_n;
  for (int s = 0; s < 250; ++s) session.Step();
  return z0 - d->qpos[z];
}

TEST(PhysicsSessionTest, StiffObjectContactsKeepAPressedMarkerOnTheTableTop) {
  // MuJoCo's default contact (time constant 0.02 s, stiffness relative to the light body's mass) lets the
  // marker sink centimetres: what made SceneReplica's marker unliftable. 5 timesteps keep it within 2 mm.
  // Measured: 10 N sinks it 40 mm by default (20 N pushes it through the 4 cm top), 1.6 mm at 5 steps.
  EXPECT_GT(MarkerSink(0, 10), 0.010);
  EXPECT_LT(MarkerSink(5 * 0.002, 10), 0.002);
  EXPECT_EQ(PickAndPlaceOptions{}.execution.contact_timeconst_steps, 5.0);
}

// How far (m) scene 65's gelatin box (lying flat: it cannot roll) slides over the table in 2 s under a
// steady sideways push of a third of what its friction can resist (friction 1 against the table: a third
// of its weight), at MuJoCo impratio `ratio`. Static friction should hold it; MuJoCo's soft friction lets
// it creep.
double BoxCreep(double ratio) {
  const std::unique_ptr<World> world = World::Load(65);
  PhysicsSession session(*world, 0.002, true);
  session.SetContactTimeConstant(5 * 0.002);
  session.SetFrictionImpedanceRatio(ratio);
  const int body = world->ObjectBody("009_gelatin_box");
  const mjModel* m = session.model();
  mjData* d = const_cast<mjData*>(session.data());  // the test pushes the body
  const int x = m->jnt_qposadr[m->body_jntadr[body]];
  for (int s = 0; s < 100; ++s) session.Step();  // settle
  const double x0 = d->qpos[x];
  d->xfrc_applied[6 * body + 0] = m->body_subtreemass[body] * 9.81 / 3;
  for (int s = 0; s < 1000; ++s) session.Step();
  return std::abs(d->qpos[x] - x0);
}

TEST(PhysicsSessionTest, FrictionImpedanceRatioStopsCreepUnderASteadyLoad) {
  // The creep that let pinched markers slide out of the pads during the hold (README, physics of an
  // attempt). Measured: 5 (the model's) slides it 0.2 mm in 2 s, 50 (the execution default) 0.02 mm.
  const double creep_model = BoxCreep(5), creep_default = BoxCreep(ExecutionOptions{}.friction_impratio);
  std::printf("box creep in 2 s: impratio 5 %.4f m, %g %.5f m\n", creep_model, ExecutionOptions{}.friction_impratio, creep_default);
  EXPECT_GT(creep_model, 0.0);
  EXPECT_LT(creep_default, 0.2 * creep_model);
  EXPECT_EQ(ExecutionOptions{}.friction_impratio, 50.0);
  EXPECT_EQ(PickAndPlaceOptions{}.execution.friction_impratio, 50.0);
  const std::unique_ptr<World> world = World::Load(65);
  PhysicsSession session(*world, 0.002, true);
  EXPECT_THROW(session.SetFrictionImpedanceRatio(0.5), std::invalid_argument);
  // Every execution (ExecuteGrasp, ExecutePickAndPlace) runs its physics with the option's ratio.
  ExecutionOptions o;
  o.friction_impratio = 42;
  EXPECT_EQ(GraspRun(*world, "009_gelatin_box", o).session().model()->opt.impratio, 42);
}

TEST(PhysicsSessionTest, ContactTimeConstantLeavesTheRobotsOwnContacts) {
  const std::unique_ptr<World> world = World::Load(65);
  PhysicsSession session(*world, 0.002, true);
  std::vector<double> robot_before;
  for (int g = 0; g < session.model()->ngeom; ++g)
    if (world->IsRobotGeom(g)) robot_before.push_back(session.model()->geom_solref[mjNREF * g]);
  session.SetContactTimeConstant(0.01);
  std::vector<double> robot_after;
  for (int g = 0; g < session.model()->ngeom; ++g) {
    if (world->IsRobotGeom(g)) robot_after.push_back(session.model()->geom_solref[mjNREF * g]);
    else EXPECT_EQ(session.model()->geom_solref[mjNREF * g], 0.01) << g;
  }
  EXPECT_EQ(robot_before, robot_after);
  EXPECT_THROW(session.SetContactTimeConstant(0), std::invalid_argument);
}

TEST(PickAndPlaceTest, ReleaseTiltTurnsTheApproachTowardStraightDownAndNoFurther) {
  const Eigen::Vector3d down(0, 0, -1);
  // A side grasp (horizontal approach): 60 deg down, about a horizontal axis.
  const Eigen::Vector3d side = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::AngleAxisd t = ReleaseTilt(side, 60);
  EXPECT_NEAR(t.angle(), 60 * M_PI / 180, 1e-12);
  EXPECT_NEAR(t.axis().z(), 0, 1e-12);
  EXPECT_NEAR((t * side).z(), -std::sin(60 * M_PI / 180), 1e-12);
  // Already 70 deg down: a 60 deg tilt stops at straight down (20 deg).
  const Eigen::Vector3d steep(std::cos(70 * M_PI / 180), 0, -std::sin(70 * M_PI / 180));
  const Eigen::AngleAxisd s = ReleaseTilt(steep, 60);
  EXPECT_NEAR(s.angle(), 20 * M_PI / 180, 1e-9);
  EXPECT_NEAR(((s * steep) - down).norm(), 0, 1e-9);
  // A top-down grasp does not turn; neither does a tilt of 0.
  EXPECT_EQ(ReleaseTilt(down, 60).angle(), 0.0);
  EXPECT_EQ(ReleaseTilt(side, 0).angle(), 0.0);
  EXPECT_EQ(PickAndPlaceOptions{}.release_tilt_deg, 90.0);
}

TEST(PickAndPlaceTest, ReleaseRollMakesTheClosingAxisHorizontalByTheSmallerTurn) {
  // A hand with its fingers stacked one above the other: approach +x, closing axis 30 deg off vertical.
  const double c = 30 * M_PI / 180;
  Eigen::Matrix3d frame;
  frame.col(0) = Eigen::Vector3d::UnitX();
  frame.col(1) = Eigen::Vector3d(0, std::sin(c), std::cos(c));
  frame.col(2) = frame.col(0).cross(frame.col(1));
  const Eigen::AngleAxisd r = ReleaseRoll(frame, 90);
  EXPECT_NEAR(((r * frame.col(1)).z()), 0, 1e-12);               // closing axis now horizontal
  EXPECT_NEAR(std::abs(r.angle()), 60 * M_PI / 180, 1e-12);      // the smaller of the 60 / 120 deg turns
  EXPECT_NEAR((r * frame.col(0) - frame.col(0)).norm(), 0, 1e-12);  // about the approach axis
  // The same hand turned 180 deg about its approach (closing and width axes reversed): again 60 deg, not 120.
  Eigen::Matrix3d flipped = frame;
  flipped.col(1) = -frame.col(1);
  flipped.col(2) = -frame.col(2);
  const Eigen::AngleAxisd f = ReleaseRoll(flipped, 90);
  EXPECT_NEAR(((f * flipped.col(1)).z()), 0, 1e-12);
  EXPECT_NEAR(std::abs(f.angle()), 60 * M_PI / 180, 1e-12);
  // Capped; and a hand whose closing axis is already horizontal does not roll.
  EXPECT_NEAR(std::abs(ReleaseRoll(frame, 20).angle()), 20 * M_PI / 180, 1e-12);
  EXPECT_NEAR(ReleaseRoll(Eigen::Matrix3d::Identity(), 90).angle(), 0, 1e-12);
  EXPECT_EQ(ReleaseRoll(frame, 0).angle(), 0.0);
  EXPECT_EQ(PickAndPlaceOptions{}.release_roll_deg, 90.0);
}

TEST(PickAndPlaceOptionsTest, ValidateNamesTheBadPhysicsSetting) {
  EXPECT_EQ(PickAndPlaceOptions{}.Validate(), "");
  PickAndPlaceOptions o;
  o.execution.contact_timeconst_steps = 1.0;  // below MuJoCo's stable 2 steps
  EXPECT_NE(o.Validate().find("contact_timeconst_steps"), std::string::npos);
  o = {};
  o.execution.friction_impratio = 0.5;  // MuJoCo's impratio is >= 1
  EXPECT_NE(o.Validate().find("friction_impratio"), std::string::npos);
  o = {};
  o.carry_velocity_scale = 0;
  EXPECT_NE(o.Validate().find("carry_velocity_scale"), std::string::npos);
  o = {};
  o.carry_max_acceleration = -1;
  EXPECT_NE(o.Validate().find("carry_max_acceleration"), std::string::npos);
  o = {};
  o.release_retreat_m = 0.5;
  EXPECT_NE(o.Validate().find("release_retreat_m"), std::string::npos);
  o = {};
  o.release_tilt_deg = 95;
  EXPECT_NE(o.Validate().find("release_tilt_deg"), std::string::npos);
  o = {};
  o.release_roll_deg = -1;
  EXPECT_NE(o.Validate().find("release_roll_deg"), std::string::npos);
}

}  // namespace
}  // namespace switchopt

namespace switchopt {
namespace {

// Scene 39's scissors (two thin boxes lying flat) held still for 1 s with the robot at its start, contacts
// 10 ms stiff as in the sequences; returns how far they moved (m) and counts the dropped contacts.
double ScissorsDrift(double max_contact_depth_m, int* dropped) {
  const std::unique_ptr<World> world = World::Load(39);
  PhysicsSession session(*world, 0.002, true);
  session.SetContactTimeConstant(0.01);
  if (max_contact_depth_m > 0) session.SetMaxContactDepth(max_contact_depth_m);
  session.SetPlannedReference(session.PlannedPositions(), JointVector::Zero());
  const int adr = session.model()->jnt_qposadr[session.model()->body_jntadr[world->ObjectBody("037_scissors")]];
  const Eigen::Vector3d p0(session.data()->qpos + adr);
  while (session.time_s() < 1.0) session.Step();
  *dropped = session.dropped_contacts();
  return (Eigen::Vector3d(session.data()->qpos + adr) - p0).norm();
}

TEST(PhysicsSessionTest, DroppingImpossiblyDeepContactsKeepsFlatScissorsOnTheTable) {
  int dropped = 0;
  // MuJoCo 2.2's box-box contact of the scissors' handle on the table top once reads 0.69 m deep: thrown off.
  EXPECT_GT(ScissorsDrift(0.0, &dropped), 0.1);
  EXPECT_EQ(dropped, 0);
  EXPECT_LT(ScissorsDrift(0.05, &dropped), 1e-3);
  EXPECT_GT(dropped, 0);
  EXPECT_THROW(PhysicsSession(*std::unique_ptr<World>(World::Load(39)), 0.002, true).SetMaxContactDepth(0.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace switchopt

namespace switchopt {
namespace {

// A recorded plan (tests/data/release_drill_104.txt): one waypoint per line, '#' lines are comments.
std::vector<JointVector> ReadPlan(const std::string& name) {
  std::ifstream in(std::string(SWITCHOPT_DATA_DIR) + "/tests/data/" + name);
  std::vector<JointVector> plan;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    JointVector q;
    for (int i = 0; i < kDof; ++i) s >> q[i];
    plan.push_back(q);
  }
  return plan;
}

// Scene 104's drill held across its handle from the side, the upper finger in the crotch under its motor
// (the all-20 run's attempt 104/random/1): with the fingers tilted 60 deg the finger still holds the motor
// up and the retreat lifts the drill along; tilted straight down it lets go. Fails when the release does
// not tilt the hand to straight down.
TEST(PickAndPlaceTest, DrillHungOnAFingerFallsOffWhenTheFingersTurnStraightDown) {
  const std::unique_ptr<World> world = World::Load(104, Arm::kRight);
  const std::vector<JointVector> plan = ReadPlan("release_drill_104.txt");
  ASSERT_EQ(plan.size(), 30u);
  const PickAndPlaceResult placed = ExecutePickAndPlace(*world, plan, "035_power_drill", 0.054);
  EXPECT_TRUE(placed.held_after_lift);
  EXPECT_TRUE(placed.released_at_drop_off) << placed.failure_reason;
  PickAndPlaceOptions sixty;
  sixty.release_tilt_deg = 60;
  const PickAndPlaceResult hung = ExecutePickAndPlace(*world, plan, "035_power_drill", 0.054, sixty);
  EXPECT_TRUE(hung.held_after_lift);
  EXPECT_EQ(hung.failure_reason, "still touching a finger after the release");
}

// Scene 33's standing bleach bottle, planned from the front with the approach 18 deg upward (the all-20
// run's attempt 33/random/1, both orders alike): the plan opens the fingers over its segment 24 -> 25,
// where the 0.1 m fingers' tips already reach the bottle's front face, so half-open fingertips push it
// over onto the pudding box and the tilted bottle is not held between both fingers. Opened at the final
// approach's first waypoint, the fingers pass either side of it and it is lifted. Fails when the fingers
// do not open before the final approach.
TEST(PickAndPlaceTest, FingersOpenBeforeTheFinalApproachPassTheStandingBottle) {
  const std::unique_ptr<World> world = World::Load(33, Arm::kLeft);
  const std::vector<JointVector> plan = ReadPlan("approach_bleach_33.txt");
  ASSERT_EQ(plan.size(), 30u);
  const double opening = 0.074;
  PickAndPlaceOptions grasp_only;  // no carry needed: the judgement is at the end of the hold
  grasp_only.execution.record_fps = 0;
  grasp_only.release_tilt_deg = 0;
  grasp_only.release_roll_deg = 0;
  const PickAndPlaceResult held = ExecutePickAndPlace(*world, plan, "021_bleach_cleanser", opening, grasp_only);
  EXPECT_TRUE(held.held_after_lift) << held.failure_reason;
  EXPECT_GT(held.execution.object_height_gain_m, 0.2);
  // The rule that allows it: the plan's final approach (from waypoint 24, the standoff, in the executor's
  // path that starts at the start configuration) sweeps into the bottle, the opened one does not; the
  // transit before it is clear, so it is kept as planned.
  std::vector<JointVector> final_approach(plan.begin() + 23, plan.end()), opened = final_approach;
  OpenFingersAhead(&opened);
  EXPECT_TRUE(OpeningAheadRepairsThePlan(*world, "021_bleach_cleanser", final_approach, opened));
  std::vector<JointVector> transit(plan.begin(), plan.begin() + 20), transit_opened = transit;
  for (JointVector& q : transit_opened) q.tail<2>().setConstant(0.037);
  EXPECT_FALSE(OpeningAheadRepairsThePlan(*world, "021_bleach_cleanser", transit, transit_opened));
  PickAndPlaceOptions as_planned = grasp_only;
  as_planned.execution.open_before_final_approach = false;
  const PickAndPlaceResult tipped = ExecutePickAndPlace(*world, plan, "021_bleach_cleanser", opening, as_planned);
  EXPECT_FALSE(tipped.held_after_lift);
}

// The carry ends where the arm stops reaching its Cartesian waypoints: a 1 m forward move of the grasping
// frame from the start configuration is cut short, a 2 cm one is kept whole. Fails when ReachedPrefix keeps
// unreachable waypoints (or drops reachable ones).
TEST(FinalApproachTest, ReachedPrefixCutsTheCarryWhereTheArmStopsReaching) {
  const std::unique_ptr<World> world = World::Load(10, Arm::kRight);
  const JointVector q0 = world->start_configuration();
  const Eigen::Vector3d far(1.0, 0, 0), near(0.02, 0, 0);
  const std::vector<JointVector> too_far = CartesianWaypoints(*world, "011_banana", q0, far, 20);
  const int reached = ReachedPrefix(*world, too_far, far, 0.01);
  EXPECT_GE(reached, 1);
  EXPECT_LT(reached, 21);
  const std::vector<JointVector> short_move = CartesianWaypoints(*world, "011_banana", q0, near, 2);
  EXPECT_EQ(ReachedPrefix(*world, short_move, near, 0.01), 3);
  EXPECT_THROW(ReachedPrefix(*world, {}, near, 0.01), std::invalid_argument);
}

TEST(FinalApproachTest, OpenFingersAheadHoldsEachFingersWidestValueFromTheStart) {
  JointVector closed = JointVector::Zero(), half = JointVector::Zero(), open = JointVector::Zero();
  closed[0] = 0.1, half[0] = 0.2, open[0] = 0.3;  // the torso moves; only the fingers change
  half[kDof - 2] = 0.02, half[kDof - 1] = 0.036;
  open[kDof - 2] = 0.039, open[kDof - 1] = 0.03;
  std::vector<JointVector> path = {closed, half, open};
  OpenFingersAhead(&path);
  for (const JointVector& q : path) {
    EXPECT_DOUBLE_EQ(q[kDof - 2], 0.039);
    EXPECT_DOUBLE_EQ(q[kDof - 1], 0.036);
  }
  EXPECT_DOUBLE_EQ(path[0][0], 0.1);
  EXPECT_DOUBLE_EQ(path[2][0], 0.3);
  ExecutionOptions bad;
  bad.open_before_final_approach = true;
  bad.final_approach_distance_m = 0;
  EXPECT_NE(bad.Validate().find("open_before_final_approach"), std::string::npos);
}

}  // namespace
}  // namespace switchopt
