// Grasp IK: joint configurations of the torso + the World's arm (kArmDof = 8) that put its grasping frame
// at a grasp pose and at its standoff pose, within joint limits and free of collisions.
//
// Method: the pose IK of sim/pose_ik.h (Levenberg-Marquardt on the weighted 6-D pose error, joint-limit
// clamping) from several seeds in order: the start configuration, then random in-limit configurations;
// the standoff from the grasp solution, then perturbations of it. The finger joints are not solved for:
// each finger is at opening_m / 2 at the grasp and 0 (closed) at the standoff, as the paper holds the
// fingers closed until the standoff.
// Units: metres and radians; poses are world-frame (base_footprint).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "models/tiago_setup.h"
#include "sim/collision_query.h"
#include "sim/kinematics.h"
#include "sim/pose_ik.h"

namespace switchopt {

// The pose IK's options (tolerances, iterations, damping: sim/pose_ik.h) and the grasp IK's own.
struct IkOptions : PoseIkOptions {
  int seeds = 8;                                // start configuration + (seeds - 1) random ones
  int standoff_seeds = 3;                       // the grasp solution, then perturbations of it
  double standoff_perturbation = 0.3;           // rad / m, uniform per joint, for the extra standoff seeds
  double max_standoff_distance = 1.5;           // largest |q_standoff - q_grasp| (8-joint norm) accepted
  bool check_collisions = true;                 // false: pose and limits only (tests, diagnostics)
  std::string Validate() const;                 // "" if valid, else a one-line reason
};

struct IkSolution {
  bool reachable = false;
  JointVector q_grasp = JointVector::Zero();     // fingers at opening / 2 each
  JointVector q_standoff = JointVector::Zero();  // fingers closed
  // The larger of the grasp and standoff errors (m, rad); infinite when nothing converged.
  double position_error_m = std::numeric_limits<double>::infinity();
  double orientation_error_rad = std::numeric_limits<double>::infinity();
  std::string failure;  // why not reachable (the furthest any seed got), "" when reachable
};

// One thread's grasp IK engine (owns a PoseIk and a Kinematics; the World is shared read-only).
class GraspIk {
 public:
  // `target_object` gets the gripper-target margin in the collision checks (may be empty). Throws
  // std::invalid_argument for invalid options or margins, or an unknown object.
  GraspIk(const World& world, const CollisionMargins& margins, const std::string& target_object,
           const IkOptions& options = {});

  using PoseResult = PoseIk::Result;
  // Pose IK of the grasping frame from `seed` (finger joints kept from the seed; clamped into the limits).
  PoseResult SolvePose(const Pose& T_world_target, const JointVector& seed) { return pose_.Solve(T_world_target, seed); }

  // Grasp + standoff IK as described above. Random seeds derive from `seed_key` only.
  IkSolution SolveGrasp(const Pose& T_world_grasp, const Pose& T_world_standoff, double opening_m, uint64_t seed_key);

  // "" if q violates no safety margin (CollisionQuery: violation > 0), else a one-line description.
  std::string CollisionAt(const JointVector& q);
  // Quick exact test: no configuration within the torso range can bring the grasping frame to `T_world_frame`
  // within the IK's tolerances. The links from the last joint's body to the grasping frame are rigid, so the
  // pose fixes where that body's origin (the wrist centre) must be; the summed link lengths from the
  // shoulder to the wrist centre cannot span the distance from the shoulder's torso-travel segment.
  bool OutOfReach(const Pose& T_world_frame) const;

  const IkOptions& options() const { return options_; }

 private:
  bool SolveStandoff(const Pose& T_world_standoff, const JointVector& q_grasp, uint64_t seed_key, PoseResult* best,
                     std::string* failure);

  const World& world_;
  IkOptions options_;
  PoseIk pose_;            // the pose iterations
  Kinematics kin_;         // full model: collision checks
  CollisionQuery collisions_;
  int site_;
  JointVector lower_, upper_;
  Eigen::Vector3d shoulder_low_, shoulder_high_;  // shoulder (arm_<side>_1) origin at the torso's limits
  Eigen::Vector3d wrist_in_frame_;  // the last joint's body origin in the grasping frame (m): fixed
  double reach_m_ = 0.0;            // summed link lengths from the shoulder's origin to the wrist centre
  double reach_slack_m_ = 0.0;      // how far the IK's tolerances let the wrist centre move
  std::vector<ContactPair> pairs_;  // scratch
};

}  // namespace switchopt
