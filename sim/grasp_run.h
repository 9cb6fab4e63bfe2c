// GraspRun: one execution of a planned grasp in MuJoCo physics, phase by phase, with the bookkeeping that
// judges it (collisions, tracking errors, finger contacts, recorded frames). ExecuteGrasp (sim/executor.h)
// runs its phases approach, open, close, lift, hold; ExecutePickAndPlace (sim/pick_and_place.h) goes on
// from the same session with carry, swing and release.
// Frames: world (== base_footprint), metres, radians, seconds.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "sim/executor.h"
#include "sim/kinematics.h"
#include "sim/physics_session.h"

namespace switchopt {

// Reference of the planning group at time t since the phase started.
using Reference = std::function<void(double t_s, JointVector* q, JointVector* qd)>;

Reference PathReference(const TimedPath& path);  // `path` must outlive the reference
// Finger references ramp linearly from their value in q_open to `finger_q` over ramp_s, then stay; the
// velocity feed-forward is zero (it would add squeeze force outside the actuators' forcerange).
Reference FingerRampReference(const JointVector& q_open, double finger_q, double ramp_s);
Reference HoldReference(const JointVector& q_hold);

// Waypoints that move the grasping frame by `delta_m` (world frame) in `steps` equal straight steps, from
// q0, keeping the planner's clearances (self and environment; the held object `target` excepted) where the
// straight move allows. The orientation stays q0's, or turns by `turn_world` (a rotation about a world axis
// through the frame's origin) in equal parts of its angle. A move with an upward part raises the torso first
// (vertical, it carries both arms and the head, so no arm-body distance changes); pose IK steps of torso +
// arm (sim/pose_ik.h) with the violated clearances stacked in take the rest. Fingers keep q0's values.
std::vector<JointVector> CartesianWaypoints(const World& world, const std::string& target, const JointVector& q0,
                                            const Eigen::Vector3d& delta_m, int steps,
                                            const Eigen::AngleAxisd& turn_world = Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitZ()));

// The index in `path` (joint waypoints) from which the grasping frame stays within distance_m of its
// position at the last waypoint: the final approach. path.size() - 1 when only the last one is (or
// distance_m <= 0), 0 when all are. Throws std::invalid_argument for an empty path.
int FinalApproachStart(const World& world, const std::vector<JointVector>& path, double distance_m);

// Every waypoint of `path` (the final approach) gets, per finger, the widest value that finger has anywhere
// on it: the fingers are open from the path's first waypoint on (ExecutionOptions::open_before_final_approach).
void OpenFingersAhead(std::vector<JointVector>* path);

// Whether the fingers of `changed` (the same waypoints as `plan` with other finger values) should replace the
// plan's: only when the plan's own sweep penetrates something between its waypoints (CollisionQuery's pairs,
// `target` the grasped object, sampled 10 points per segment, linear in the joints as TimedPath moves:
// scene 33's bleach, whose half-open fingertips went 1.2 mm into its face) and `changed`'s does not come
// nearer where it matters: every pair within its safety margin somewhere on `changed` comes at least as near
// somewhere on `plan`. A plan that is clear between its waypoints is kept: for scene 10's banana, approached
// from above, the open fingertips 2 mm above it from the standoff on came down on it, which the plan's
// closed ones passed (held 1 -> 0 when opened regardless).
bool OpeningAheadRepairsThePlan(const World& world, const std::string& target, const std::vector<JointVector>& plan,
                                const std::vector<JointVector>& changed);

// The gripper's widest opening (m): both fingers at their 0.045 m stop.
constexpr double kMaxFingerOpeningM = 0.09;

// A plan's preconditions for ExecuteGrasp and ExecutePickAndPlace: waypoints not empty, grasp_opening_m in
// [0, kMaxFingerOpeningM]; throws std::invalid_argument naming `caller`.
void CheckGraspPlan(const char* caller, const std::vector<JointVector>& waypoints, double grasp_opening_m);

class GraspRun {
 public:
  GraspRun(const World& world, const std::string& target, const ExecutionOptions& options);

  TimingLimits Limits() const { return ExecutionTimingLimits(world_, options_); }
  // Tracks `ref` for duration_s; returns the reference at the end of the phase.
  JointVector RunPhase(const char* phase, double duration_s, const Reference& ref);
  // Runs the grasp phases (approach through `waypoints` from the start configuration, open to
  // grasp_opening_m, close, lift by options.lift_height_m, hold) and returns the final reference;
  // fills result->finger_object_contacts_after_close.
  JointVector RunGraspPhases(const std::vector<JointVector>& waypoints, double grasp_opening_m, ExecutionResult* result);

  // Finger-target contact points now; *both: each finger touches the target.
  int FingerTargetContacts(bool* both) const;
  // The target's height gain since the start and whether both fingers touch it, now.
  void Measure(ExecutionResult* r) const;
  // Records the final frame (labelled `phase`), measures, and moves frames, collisions and tracking
  // errors into r.
  void Finish(const char* phase, ExecutionResult* r);
  const PhysicsSession& session() const { return session_; }

 private:
  void Observe(const char* phase, const JointVector& q_ref, int step);
  void RecordFrame(const char* phase);
  void CheckContacts(const char* phase);

  const World& world_;
  const ExecutionOptions& options_;
  PhysicsSession session_;
  Kinematics kin_;  // FK for the Cartesian tracking error
  const std::string target_;
  const int site_;
  const int target_body_;
  int finger_body_[2] = {-1, -1};
  int target_qpos_z_ = 0;
  double start_z_ = 0.0;
  double next_frame_s_ = 0.0;
  bool collision_ = false;
  std::set<std::pair<int, int>> seen_;
  std::vector<std::string> collisions_;
  std::vector<ExecutionFrame> frames_;
  double max_joint_error_ = 0.0;
  double max_cartesian_error_ = 0.0;
};

}  // namespace switchopt
