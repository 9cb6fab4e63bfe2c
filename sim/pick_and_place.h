// ExecutePickAndPlace: SceneReplica's pick-and-place protocol for one object, in MuJoCo physics, adapted to
// the TIAGo++ (shared facts scenereplica_all20.md §3):
//   approach, open, close, lift, hold  as ExecuteGrasp (sim/executor.h), with SceneReplica's +0.25 m lift;
//   "carry":   only when the object is held after the lift: the grasping frame moves in a straight line
//              (constant height and orientation) to x = drop_off_x_m, SceneReplica's Cartesian move, timed
//              with the carry limits (carry_velocity_scale, carry_max_acceleration) like the swing;
//   "swing":   arm_<side>_1 (the TIAGo's vertical shoulder joint, its counterpart of the Fetch's
//              shoulder_pan) turns until the grasping frame lies swing_deg outward from straight ahead about
//              that joint's axis, toward the arm's own side (right arm to -y, left arm to +y); the Fetch's
//              pan goes to the absolute angle +-60 deg, where 0 points straight ahead, which is the same
//              place for a pan joint at the arm's root. Clamped to the joint's limits;
//   "release": the fingers open fully, the open hand rolls about its approach axis until its closing axis is
//              horizontal (ReleaseRoll, at most release_roll_deg), turns its approach axis release_tilt_deg toward
//              straight down (ReleaseTilt), the grasping frame backs off release_retreat_m along its
//              approach axis, and everything settles for release_settle_s (also after a failed grasp, so
//              that the scene left behind is at rest).
// Judgement: held_after_lift = the object rose >= execution.min_height_gain_m and both fingers touch it at
// the end of the hold (contacts with anything else do not fail a pick: they show up as collisions and as
// disturbed objects); released_at_drop_off = held, and after the release no finger touches it and its
// centre is outside the table top's footprint (it fell beside the table).
// Frames: world (== base_footprint), metres, radians, seconds.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "sim/executor.h"

namespace switchopt {

struct PickAndPlaceOptions {
  ExecutionOptions execution = SceneReplicaExecution();  // grasp phases; see SceneReplicaExecution
  double drop_off_x_m = 0.78;     // SceneReplica's Cartesian move target (world x of the grasping frame), in [0, 2]
  double swing_deg = 60.0;        // SceneReplica's shoulder pan, outward from straight ahead, (0, 120]
  int carry_steps = 20;           // Cartesian waypoints of the carry (each reached by pose IK steps), >= 1
  // Carry and swing timing with the object held: a held object's inertial load is its mass times the hand's
  // acceleration, which the pads' friction must carry besides the weight, and the swing turns the shoulder
  // with the hand ~0.7 m out. At the approach's 2 rad/s^2 that is ~1.4 m/s^2 tangential, enough to twist a
  // drill held off its centre of mass out of the pads; 0.5 rad/s^2 keeps it near 0.35 m/s^2 (< 4 % of g).
  // The carry ends at its last waypoint the arm reaches (ReachedPrefix): beyond the arm's reach the pose IK
  // steps of CartesianWaypoints leave the hand short and turned, waypoint to waypoint differently, and
  // tracking that jerks a held object about (scene 39's scissors, pinched top-down 1.10 m high, were shaken
  // out 0.1 m before x = 0.78, both orders). The swing then takes it beside the table from there.
  double carry_reach_tolerance_m = 0.01;  // > 0
  double carry_velocity_scale = 0.25;   // fraction of the URDF velocity limits, (0, 1]
  double carry_max_acceleration = 0.5;  // per joint, rad/s^2 (m/s^2 torso), > 0
  double release_open_s = 0.5;    // finger ramp to fully open (s), > 0
  // After the fingers opened, the grasping frame backs off this far along its approach axis (the way it
  // came in), so an object resting on a finger (a mug's handle, a drill's grip) slides off before the
  // release is judged; 0 = no retreat.
  double release_retreat_m = 0.10;      // in [0, 0.3]
  // Before the retreat, the open hand turns its approach axis this far toward straight down (no further than
  // down; a top-down grasp does not turn), about the horizontal axis across it: an object left resting on top
  // of a finger (the drill's motor over a finger, the grip of a side grasp) slides off the fingertips
  // instead of riding back with the retreat; 90 (fingers straight down) rather than 60: at 60 a finger in
  // the crotch under a drill's motor still held it up, and the retreat, then 60 deg upward, lifted it along.
  // 0 = no tilt.
  double release_tilt_deg = 90.0;       // in [0, 90]
  // Before the tilt, the open hand rolls about its approach axis (by the smaller turn, at most this far)
  // until its closing axis is horizontal: a hand whose fingers are stacked one above the other leaves the
  // object lying on the lower finger when it opens, and the tilt then wedges it diagonally between both
  // fingers (the drill's motor on the lower, its chuck against the upper); rolled, the lower finger swings
  // out from under it. 0 = no roll.
  double release_roll_deg = 90.0;       // in [0, 90]
  double release_settle_s = 1.5;  // settling after the fingers opened (s), >= 0.2: a dropped object lands

  // SceneReplica's grasp phases on the TIAGo++: the +0.25 m lift; object and table contacts 5 timesteps
  // stiff (ExecutionOptions::contact_timeconst_steps) so that the 10 N squeeze, ~65x a 16 g marker's weight,
  // does not press it 2.5 cm into the table top (measured by `sequence --replay` on the 23 failed
  // executions of the first all-20 run: 3 steps made 3 of them unstable, 5 none, 8 lost the gain). The
  // squeeze stays at the grasp generator's 10 N: its 16 N URDF maximum lifted 2 fewer of those 23.
  static ExecutionOptions SceneReplicaExecution() {
    ExecutionOptions e;
    e.lift_height_m = 0.25;  // SceneReplica: a Cartesian +0.25 m in z
    e.lift_ik_steps = 25;    // 1 cm per waypoint, as ExecuteGrasp's default lift
    e.contact_timeconst_steps = 5.0;
    e.final_approach_distance_m = 0.12;  // the 0.10 m standoff and 2 cm for the plan's standoff tolerance
    e.final_approach_speed = 0.3;
    e.open_before_final_approach = true;  // fingertips that reached the target still half-closed tipped it
    e.max_contact_depth_m = 0.05;  // 2x the deepest real sink seen (2.5 cm), far below the 0.69 m error
    return e;
  }
  std::string Validate() const;  // "" if valid, else a one-line reason
};

// A movable object's pose: its free joint's qpos (world frame; quaternion w, x, y, z).
struct ObjectPose {
  std::string name;
  std::array<double, 3> position{};
  std::array<double, 4> quat_wxyz{1, 0, 0, 0};
};

struct PickAndPlaceResult {
  ExecutionResult execution;   // every phase; frames through the release; success = released_at_drop_off
  bool held_after_lift = false;
  bool released_at_drop_off = false;
  std::string failure_reason;  // "" on success, else one line
  std::vector<ObjectPose> final_poses;  // every object of the scene (World::object_names order), after the release
};

// The objects' poses in a full qpos vector of `world`'s model (World::start_qpos(): the scene's own poses).
std::vector<ObjectPose> ObjectPoses(const World& world, const std::vector<double>& qpos);

// Whether a world point lies above the footprint of the table top (the highest box of body "table"), in x, y.
bool OverTableTop(const World& world, const std::array<double, 3>& p_world);

// The release's roll of the open hand about its approach axis (frame: the grasping frame's axes in the world,
// columns approach, closing, pad width): the smaller turn, capped at max_roll_deg, that makes the closing
// axis horizontal; angle 0 when it already is.
Eigen::AngleAxisd ReleaseRoll(const Eigen::Matrix3d& frame, double max_roll_deg);

// The release's turn of the open hand: about the horizontal axis approach x down, by tilt_deg or the angle
// from `approach` (world unit vector) to straight down if that is less; angle 0 for a hand pointing down.
Eigen::AngleAxisd ReleaseTilt(const Eigen::Vector3d& approach, double tilt_deg);

// How many waypoints of `path` (from path[0], which counts as reached) the arm reaches: path[k] is the
// Cartesian move's k / (size - 1) of delta_m (world frame, m) from path[0]'s grasping frame at its
// orientation (CartesianWaypoints); it is reached while the position error plus 0.1 m x the orientation
// error (rad; the displacement at the fingertips) is within tolerance_m. Throws std::invalid_argument for
// an empty path.
int ReachedPrefix(const World& world, const std::vector<JointVector>& path, const Eigen::Vector3d& delta_m,
                  double tolerance_m);

// `waypoints` and grasp_opening_m as ExecuteGrasp's. Throws std::invalid_argument for invalid options, an
// empty or non-finite plan, an unknown object or a bad opening.
PickAndPlaceResult ExecutePickAndPlace(const World& world, const std::vector<JointVector>& waypoints,
                                       const std::string& target_object, double grasp_opening_m,
                                       const PickAndPlaceOptions& options = {});

}  // namespace switchopt
