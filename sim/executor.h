// Executes a planned grasp in MuJoCo physics and judges it: approach along the planned waypoints, close
// the gripper with a force limit, lift the grasping frame, hold, then check that the object came along.
//
// Phases (ExecutionFrame::phase):
//   "approach": the plan, time-parameterized within the URDF velocity limits (sim/trajectory_timing.h),
//               tracked by the position servos (sim/physics_session.h). Fingers follow the plan's finger
//               joints (the plan opens them after its standoff waypoint). With final_approach_distance_m
//               > 0 the plan's tail whose grasping frame stays that close to the grasp position (the
//               standoff-to-grasp move, planned 2 mm clear of the target) runs at final_approach_speed of
//               the approach's velocity and acceleration limits (FinalApproachStart, sim/grasp_run.h).
//   "open":     fingers driven to grasp_opening_m / 2 each (a no-op when the plan already ends there).
//   "close":    finger references ramp to options.close_overtravel_m below the closed stop over
//               close_duration_s, then settle for close_settle_s. The finger actuators' forcerange is
//               +-close_force_n, so each finger squeezes with at most close_force_n.
//   "lift":     the grasping frame moves lift_height_m straight up (world z) at a fixed orientation: the
//               torso rises first (it is vertical and carries both arms and the head, so no arm-body
//               distance changes), and steps of the pose IK (sim/pose_ik.h: damped least squares on
//               torso + arm) take what its upper limit leaves, with the violated clearances of the
//               default CollisionMargins (self, environment; the held object excepted) stacked into the
//               least squares; from the final planned configuration, time-parameterized like the approach.
//   "hold":     every reference fixed for hold_duration_s.
//
// Judgement:
//   collision: any contact (dist < 0, margins are 0 in physics) between a robot geom and a geom that is
//              not the target object (table, floor, other objects), or between two robot geoms (self
//              contacts exist only for the model's explicit <pair> elements), in ANY phase.
//   success:   no collision, object height gain >= min_height_gain_m, and both fingers touch the object
//              at the end of the hold (object_between_fingers).
// Frames: world (== base_footprint), metres, radians, seconds.
#pragma once

#include <string>
#include <vector>

#include "sim/trajectory_timing.h"
#include "sim/world.h"

namespace switchopt {

struct ExecutionOptions {
  double velocity_scale = 0.5;          // fraction of the URDF velocity limits used, (0, 1]
  double max_acceleration = 2.0;        // per joint, rad/s^2 (m/s^2 for torso and fingers), > 0
  double min_segment_duration_s = 0.02; // floor for each waypoint-to-waypoint segment, >= 0
  // The final approach, timed apart: the servos lag the reference by a few mm at the approach's speed
  // (~5 mm at 0.5 of the limits), more than the 2 mm the plan keeps from the target from its standoff on, so
  // a finger touched the target on the way in, pushed or tipped it and the close missed (every "not lifted"
  // after a plan that `sequence --replay` showed in the all-20 run at 83c5c4d but the scissors). The plan's
  // tail whose grasping frame stays within final_approach_distance_m of its grasp position runs at
  // final_approach_speed times velocity_scale and max_acceleration. 0 = no separate final approach.
  double final_approach_distance_m = 0.0;  // >= 0 (the physics sequences: the 0.10 m standoff + 0.02)
  double final_approach_speed = 1.0;       // (0, 1]
  // Fingers open at the start of the final approach, before the arm moves on: the fingers are ~0.1 m long,
  // as long as the standoff, so the plan's fingertips reach the target's near face while the plan still
  // has them opening (its waypoints closed at the standoff, open at the next); the arm's straight
  // interpolation swept half-open fingertips into the face of scene 33's standing bleach bottle, which
  // tipped onto a neighbour and was not held (both orders). With this, when the plan's own final approach
  // penetrates something between its waypoints and the opened one comes no nearer to anything
  // (OpeningAheadRepairsThePlan, sim/grasp_run.h), the arm holds at the final approach's first waypoint while
  // the fingers go to the widest the plan opens them there on (per finger), and the final approach keeps
  // them that open. Needs final_approach_distance_m > 0. SceneReplica's scripts, too, open the gripper
  // before the move in from the standoff.
  bool open_before_final_approach = false;  // (the physics sequences: true)
  double close_force_n = 10.0;          // squeeze force limit per finger (N), (0, 16]: URDF effort is 16 N
  double close_overtravel_m = 0.02;     // finger reference below the closed stop while closing (m), >= 0
  double close_duration_s = 0.8;        // finger reference ramp from open to closed (s), > 0
  double close_settle_s = 0.4;          // wait after the ramp before lifting (s), >= 0
  double lift_height_m = 0.10;          // grasping-frame lift (m), > 0
  int lift_ik_steps = 10;               // lift waypoints (each reached by pose IK steps from the previous), >= 1
  double hold_duration_s = 2.0;         // hold after the lift (s), >= 0
  double timestep_s = 0.002;            // physics timestep (s), (0, 0.01]
  bool gravity_compensation = true;     // ideal gravity compensation of the robot (physics_session.h)
  double record_fps = 10.0;             // ExecutionFrame snapshots per simulated second; 0 = none
  double min_height_gain_m = 0.05;      // success threshold on the object's height gain (m), >= 0
  int max_reported_collisions = 5;      // distinct colliding geom pairs listed in the result, >= 0
  // Object and table contact stiffness: 0 keeps the model's (MuJoCo's default time constant 0.02 s); k > 0
  // sets the time constant of every non-robot geom to k timesteps (PhysicsSession::SetContactTimeConstant;
  // the finger pads already have 3 steps). With 0.02 s a 16 g marker pinched at 10 N is pressed 2.5 cm into
  // the table (the sink is ~ force / (mass k_contact), k_contact ~ 1 / timeconst^2); 5 steps, 16x stiffer.
  double contact_timeconst_steps = 0.0;  // 0 or >= 2 (the physics sequences use 5)
  // Friction impedance ratio (PhysicsSession::SetFrictionImpedanceRatio, MuJoCo's impratio): how firmly a
  // contact's friction holds a load inside its cone. With the model's 5, pinched light objects slid out of
  // the pads under their own weight within seconds (soft-friction creep: the marker 8 times in the all-20
  // sequences); 50 keeps them (`sequence --replay` of that run's 27 failed executions: 17 placed).
  double friction_impratio = 50.0;       // >= 1
  // Speed only: the solver on sparse Jacobians (PhysicsSession::UseSparseJacobian); false = MuJoCo's choice.
  bool sparse_jacobian = false;
  // Contacts deeper than this are dropped as the collision routine's error (PhysicsSession::SetMaxContactDepth:
  // MuJoCo 2.2's box-box test threw scene 39's scissors off the table with a 0.69 m deep contact); 0 = keep all.
  double max_contact_depth_m = 0.0;  // 0 or > 0 (the physics sequences: 0.05)

  std::string Validate() const;  // "" if valid, else a one-line reason
};

// One snapshot for rendering: the full qpos of the model (robot AND objects).
struct ExecutionFrame {
  double t_s = 0.0;
  std::vector<double> qpos;  // mjModel::nq values
  std::string phase;         // "approach", "open", "close", "lift" or "hold"
};

struct ExecutionResult {
  bool success = false;
  std::string failure_reason;           // "" on success, else one line ("collision: ...", "not lifted: ...")
  bool collision = false;
  std::vector<std::string> collisions;  // first distinct pairs: "geomA|geomB at t=1.23s (phase)"
  double max_joint_tracking_error = 0.0;       // torso + arm, |q - q_ref| max over time, rad (m for torso)
  double max_cartesian_tracking_error_m = 0.0; // grasping-frame position vs FK of the reference
  int finger_object_contacts_after_close = 0;  // finger-target contact points at the end of "close"
  double object_height_gain_m = 0.0;           // target body z at the end minus at the start
  bool object_between_fingers = false;         // both fingers touch the target at the end of "hold"
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;               // sim_time_s / wall_time_s
  std::vector<ExecutionFrame> frames;          // at options.record_fps, plus the final state
};

// The time parameterization ExecuteGrasp gives a plan (sim/trajectory_timing.h) under `options`.
TimingLimits ExecutionTimingLimits(const World& world, const ExecutionOptions& options);

// `waypoints` are planning-group configurations (World::group() joint order); the robot starts at the
// World's start configuration, so the path begins there and passes through every waypoint.
// `target_object` is a YCB id of the scene; grasp_opening_m is the finger gap (sum of both fingers, m,
// in [0, 0.09]) to open to before closing.
// Throws std::invalid_argument for invalid options, an empty or non-finite plan, an unknown object or
// a bad opening.
ExecutionResult ExecuteGrasp(const World& world, const std::vector<JointVector>& waypoints,
                             const std::string& target_object, double grasp_opening_m,
                             const ExecutionOptions& options = {});

}  // namespace switchopt
