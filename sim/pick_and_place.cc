#include "sim/pick_and_place.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "models/angles.h"
#include "sim/grasp_run.h"
#include "sim/option_check.h"

namespace switchopt {
namespace {

using option_check::Check;

// The planning-vector index of arm_<side>_1_joint: the torso comes first.
constexpr int kShoulderJointIndex = kTorsoIndex + 1;

// The arm_<side>_1 configuration that puts the grasping frame swing_deg outward from straight ahead about
// that joint's (vertical) axis, from q; clamped to the joint's limits.
JointVector SwingConfiguration(const World& world, const JointVector& q, double swing_deg) {
  Kinematics kin(world);
  kin.SetConfiguration(q);
  const mjModel* m = world.model();
  const mjData* d = kin.data();
  const int joint = mj_name2id(m, mjOBJ_JOINT, world.group().joint_names[kShoulderJointIndex].c_str());
  const Eigen::Vector3d anchor(d->xanchor + 3 * joint), axis(d->xaxis + 3 * joint);
  const Eigen::Vector3d hand = kin.FramePose(world.FrameSite(world.grasp_frame())).position;
  const double azimuth = std::atan2(hand.y() - anchor.y(), hand.x() - anchor.x());
  const double outward = world.group().arm == Arm::kRight ? -1.0 : 1.0;  // toward the arm's own side
  const double turn = outward * swing_deg * kPi / 180.0 - azimuth;       // about world +z
  JointVector out = q;
  out[kShoulderJointIndex] = std::clamp(q[kShoulderJointIndex] + (axis.z() >= 0 ? turn : -turn),
                                        world.lower_limits()[kShoulderJointIndex],
                                        world.upper_limits()[kShoulderJointIndex]);
  return out;
}

// The timing of the moves with the object held (carry, swing).
TimingLimits CarryLimits(const World& world, const PickAndPlaceOptions& options) {
  TimingLimits l = ExecutionTimingLimits(world, options.execution);
  l.max_velocity = world.velocity_limits() * options.carry_velocity_scale;
  l.max_acceleration = options.carry_max_acceleration;
  return l;
}

}  // namespace

int ReachedPrefix(const World& world, const std::vector<JointVector>& path, const Eigen::Vector3d& delta_m,
                  double tolerance_m) {
  if (path.empty()) throw std::invalid_argument("ReachedPrefix: empty path");
  Kinematics kin(world);
  const int site = world.FrameSite(world.grasp_frame());
  kin.SetConfiguration(path.front());
  const Pose T0 = kin.FramePose(site);
  const int steps = static_cast<int>(path.size()) - 1;
  for (int k = 1; k <= steps; ++k) {
    kin.SetConfiguration(path[k]);
    const Pose T = kin.FramePose(site);
    const Eigen::Vector3d want = T0.position + delta_m * static_cast<double>(k) / steps;
    // Orientation error as the displacement it causes 0.1 m out along the hand (the fingers' length).
    const double turn = T.rotation.angularDistance(T0.rotation);
    if ((T.position - want).norm() + 0.1 * turn > tolerance_m) return k;
  }
  return steps + 1;
}

namespace {

// "carry", "swing": the held object to the drop-off beside the robot; returns the final reference.
JointVector CarryToDropOff(GraspRun& run, const World& world, const std::string& target, const JointVector& q_held,
                           const PickAndPlaceOptions& options) {
  Kinematics kin(world);
  kin.SetConfiguration(q_held);
  const Eigen::Vector3d hand = kin.FramePose(world.FrameSite(world.grasp_frame())).position;
  const TimingLimits limits = CarryLimits(world, options);
  const Eigen::Vector3d delta(options.drop_off_x_m - hand.x(), 0, 0);
  std::vector<JointVector> waypoints = CartesianWaypoints(world, target, q_held, delta, options.carry_steps);
  waypoints.resize(ReachedPrefix(world, waypoints, delta, options.carry_reach_tolerance_m));
  const TimedPath carry(waypoints, limits);
  JointVector q = run.RunPhase("carry", carry.duration_s(), PathReference(carry));
  const TimedPath swing({q, SwingConfiguration(world, q, options.swing_deg)}, limits);
  return run.RunPhase("swing", swing.duration_s(), PathReference(swing));
}

// The grasping frame's axes in the world at q (columns: approach, closing, pad width).
Eigen::Matrix3d FrameRotation(const World& world, const JointVector& q) {
  Kinematics kin(world);
  kin.SetConfiguration(q);
  return kin.FramePose(world.FrameSite(world.grasp_frame())).rotation.toRotationMatrix();
}

// The grasping frame's approach axis (its +x, the axis the standoff is taken along) in the world at q.
Eigen::Vector3d ApproachAxis(const World& world, const JointVector& q) { return FrameRotation(world, q).col(0); }

}  // namespace

Eigen::AngleAxisd ReleaseRoll(const Eigen::Matrix3d& frame, double max_roll_deg) {
  const Eigen::Vector3d approach = frame.col(0), closing = frame.col(1), width = frame.col(2);
  // Turning by a about approach takes closing to cos(a) closing + sin(a) width; its world z is 0 at
  // a = atan2(-closing.z, width.z), taken in (-90, 90] deg (the smaller of the two turns).
  double a = std::atan2(-closing.z(), width.z());
  if (a > kPi / 2) a -= kPi;
  if (a <= -kPi / 2) a += kPi;
  const double cap = max_roll_deg * kPi / 180.0;
  a = std::clamp(a, -cap, cap);
  return Eigen::AngleAxisd(a, approach.normalized());
}

Eigen::AngleAxisd ReleaseTilt(const Eigen::Vector3d& approach, double tilt_deg) {
  const Eigen::Vector3d down(0, 0, -1);
  const Eigen::Vector3d axis = approach.cross(down);
  const double to_down = std::atan2(axis.norm(), approach.dot(down));  // angle from the approach to straight down
  if (axis.norm() < 1e-9) return Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitZ());
  return Eigen::AngleAxisd(std::min(tilt_deg * kPi / 180.0, to_down), axis.normalized());
}

namespace {

// Turns the grasping frame about its origin by `turn`, in 5 deg waypoints, as one "release" phase; returns
// the final reference.
JointVector TurnHand(GraspRun& run, const World& world, const std::string& target, const JointVector& q,
                     const Eigen::AngleAxisd& turn) {
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(turn.angle()) / (5 * kPi / 180))));
  const TimedPath path(CartesianWaypoints(world, target, q, Eigen::Vector3d::Zero(), steps, turn), run.Limits());
  return run.RunPhase("release", path.duration_s(), PathReference(path));
}

// "release": fingers fully open; the hand rolls until its fingers are side by side (ReleaseRoll), then the
// fingers tilt down (ReleaseTilt), so that an object left resting on a finger (a drill's motor over the top
// finger, a mug's handle) slides off its end; then the grasping frame backs off along its approach axis;
// returns the final reference.
JointVector Release(GraspRun& run, const World& world, const std::string& target, JointVector q,
                    const PickAndPlaceOptions& options) {
  q = run.RunPhase("release", options.release_open_s, FingerRampReference(q, kMaxFingerOpeningM / 2, options.release_open_s));
  if (options.release_roll_deg > 0) {
    const Eigen::AngleAxisd roll = ReleaseRoll(FrameRotation(world, q), options.release_roll_deg);
    if (std::abs(roll.angle()) > 1e-3) q = TurnHand(run, world, target, q, roll);
  }
  const Eigen::AngleAxisd tilt = ReleaseTilt(ApproachAxis(world, q), options.release_tilt_deg);
  if (tilt.angle() > 0) q = TurnHand(run, world, target, q, tilt);
  if (options.release_retreat_m > 0) {
    const Eigen::Vector3d approach = ApproachAxis(world, q);
    const int steps = std::max(1, static_cast<int>(std::ceil(options.release_retreat_m / 0.01)));  // 1 cm waypoints
    const TimedPath back(CartesianWaypoints(world, target, q, -options.release_retreat_m * approach, steps), run.Limits());
    q = run.RunPhase("release", back.duration_s(), PathReference(back));
  }
  return q;
}

}  // namespace

std::string PickAndPlaceOptions::Validate() const {
  if (const std::string e = execution.Validate(); !e.empty()) return e;
  for (const std::string& e :
       {Check(drop_off_x_m >= 0 && drop_off_x_m <= 2, "drop_off_x_m must be in [0, 2] m"),
        Check(swing_deg > 0 && swing_deg <= 120, "swing_deg must be in (0, 120]"),
        Check(carry_steps >= 1, "carry_steps must be >= 1"),
        Check(carry_reach_tolerance_m > 0, "carry_reach_tolerance_m must be > 0"),
        Check(carry_velocity_scale > 0 && carry_velocity_scale <= 1, "carry_velocity_scale must be in (0, 1]"),
        Check(carry_max_acceleration > 0, "carry_max_acceleration must be > 0"),
        Check(release_retreat_m >= 0 && release_retreat_m <= 0.3, "release_retreat_m must be in [0, 0.3] m"),
        Check(release_tilt_deg >= 0 && release_tilt_deg <= 90, "release_tilt_deg must be in [0, 90]"),
        Check(release_roll_deg >= 0 && release_roll_deg <= 90, "release_roll_deg must be in [0, 90]"),
        Check(release_open_s > 0, "release_open_s must be > 0"),
        Check(release_settle_s >= 0.2, "release_settle_s must be >= 0.2 s")})
    if (!e.empty()) return "PickAndPlaceOptions: " + e;
  return "";
}

std::vector<ObjectPose> ObjectPoses(const World& world, const std::vector<double>& qpos) {
  const mjModel* m = world.model();
  if (static_cast<int>(qpos.size()) != m->nq) throw std::invalid_argument("ObjectPoses: qpos size does not fit the model");
  std::vector<ObjectPose> poses;
  for (const std::string& name : world.object_names()) {
    const int adr = m->jnt_qposadr[m->body_jntadr[world.ObjectBody(name)]];
    ObjectPose p;
    p.name = name;
    for (int i = 0; i < 3; ++i) p.position[i] = qpos[adr + i];
    for (int i = 0; i < 4; ++i) p.quat_wxyz[i] = qpos[adr + 3 + i];
    poses.push_back(p);
  }
  return poses;
}

bool OverTableTop(const World& world, const std::array<double, 3>& p) {
  const mjModel* m = world.model();
  const int table = mj_name2id(m, mjOBJ_BODY, "table");
  MjDataPtr data = world.NewData();
  mj_kinematics(m, data.get());
  int top = -1;
  double top_z = -1e9;
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_bodyid[g] == table && m->geom_type[g] == mjGEOM_BOX && data->geom_xpos[3 * g + 2] + m->geom_size[3 * g + 2] > top_z)
      top = g, top_z = data->geom_xpos[3 * g + 2] + m->geom_size[3 * g + 2];
  if (top < 0) return false;
  return std::abs(p[0] - data->geom_xpos[3 * top]) <= m->geom_size[3 * top] &&
         std::abs(p[1] - data->geom_xpos[3 * top + 1]) <= m->geom_size[3 * top + 1];
}

PickAndPlaceResult ExecutePickAndPlace(const World& world, const std::vector<JointVector>& waypoints,
                                       const std::string& target_object, double grasp_opening_m,
                                       const PickAndPlaceOptions& options) {
  if (const std::string err = options.Validate(); !err.empty()) throw std::invalid_argument(err);
  CheckGraspPlan("ExecutePickAndPlace", waypoints, grasp_opening_m);
  const ExecutionOptions& e = options.execution;
  GraspRun run(world, target_object, e);
  PickAndPlaceResult r;
  JointVector q = run.RunGraspPhases(waypoints, grasp_opening_m, &r.execution);
  ExecutionResult at_hold;
  run.Measure(&at_hold);
  r.held_after_lift = at_hold.object_height_gain_m >= e.min_height_gain_m && at_hold.object_between_fingers;
  if (r.held_after_lift) q = CarryToDropOff(run, world, target_object, q, options);
  q = Release(run, world, target_object, q, options);
  run.RunPhase("release", options.release_settle_s, HoldReference(q));
  run.Finish("release", &r.execution);
  // The summary's height gain and finger contact are those at the end of the hold (what judges the grasp).
  r.execution.object_height_gain_m = at_hold.object_height_gain_m;
  r.execution.object_between_fingers = at_hold.object_between_fingers;

  const std::vector<double>& final_qpos = r.execution.frames.back().qpos;
  r.final_poses = ObjectPoses(world, final_qpos);
  const ObjectPose& target = *std::find_if(r.final_poses.begin(), r.final_poses.end(),
                                           [&](const ObjectPose& p) { return p.name == target_object; });
  const bool any_finger = run.FingerTargetContacts(nullptr) > 0;
  r.released_at_drop_off = r.held_after_lift && !any_finger && !OverTableTop(world, target.position);
  if (!r.held_after_lift)
    r.failure_reason = at_hold.object_height_gain_m < e.min_height_gain_m ? "not lifted" : "not held between both fingers after the lift";
  else if (!r.released_at_drop_off)
    r.failure_reason = any_finger ? "still touching a finger after the release" : "fell back onto the table";
  r.execution.success = r.released_at_drop_off;
  r.execution.failure_reason = r.failure_reason;
  return r;
}

}  // namespace switchopt
