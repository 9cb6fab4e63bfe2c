// Grasp IK: joint configurations of the torso + the World's arm (kArmDof = 8) that put its grasping frame at a grasp
// pose and at its standoff pose, within joint limits and free of collisions.
//
// Method: Levenberg-Marquardt on the 6-D pose error (position in m; orientation as the world-frame
// rotation vector, weighted by orientation_weight_m_per_rad) with the analytic site Jacobian from
// Kinematics; steps are clamped to the joint limits, and joints pinned at a limit that the step pushes
// further out are dropped from that step. Several seeds are tried in order: the start configuration, then
// random in-limit configurations. The finger joints are not solved for: each finger is at opening_m / 2 at
// the grasp and 0 (closed) at the standoff, as the paper holds the fingers closed until the standoff.
// Units: metres and radians; poses are world-frame (base_footprint).
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include "models/tiago_setup.h"
#include "sim/chain_kinematics.h"
#include "sim/collision_query.h"
#include "sim/kinematics.h"

namespace switchopt {

struct IkOptions {
  double position_tolerance_m = 1e-3;           // accepted position error of the grasping frame
  double orientation_tolerance_rad = 0.00872665;  // accepted orientation error (0.5°)
  int max_iterations = 80;                      // LM iterations per seed
  int seeds = 8;                                // start configuration + (seeds - 1) random ones
  double orientation_weight_m_per_rad = 0.2;    // error metric: metres per radian
  double initial_damping = 0.01;                // LM damping lambda (m); adapted per step
  double max_step = 0.3;                        // largest change of one joint per iteration (rad or m)
  int stall_window = 10;                        // a seed stops when its weighted error did not shrink ...
  double stall_ratio = 0.5;                     // ... below this fraction over the last stall_window iterations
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

// The pose error of a frame: position (m) and rotation angle (rad) between T_world_frame and target.
struct PoseError {
  double position_m = 0.0, orientation_rad = 0.0;
};
PoseError PoseErrorOf(const Pose& T_world_frame, const Pose& T_world_target);

// One thread's IK engine (owns a Kinematics; the World is shared read-only).
class IkSolver {
 public:
  // `target_object` gets the gripper-target margin in the collision checks (may be empty). Throws
  // std::invalid_argument for invalid options or margins, or an unknown object.
  IkSolver(const World& world, const CollisionMargins& margins, const std::string& target_object,
           const IkOptions& options = {});

  struct PoseResult {
    bool converged = false;
    JointVector q = JointVector::Zero();  // best configuration found (fingers as in the seed)
    PoseError error;
    int iterations = 0;
  };
  // Pose IK of the grasping frame from `seed` (finger joints kept from the seed; clamped into the limits).
  PoseResult SolvePose(const Pose& T_world_target, const JointVector& seed);

  // Grasp + standoff IK as described above. Random seeds derive from `seed_key` only.
  IkSolution SolveGrasp(const Pose& T_world_grasp, const Pose& T_world_standoff, double opening_m, uint64_t seed_key);

  // "" if q violates no safety margin (CollisionQuery: violation > 0), else a one-line description.
  std::string CollisionAt(const JointVector& q);
  // Quick exact test: no configuration within the torso range can bring the grasping frame to `p_world` (the
  // summed link lengths from the shoulder to the frame cannot span the distance).
  bool OutOfReach(const Eigen::Vector3d& p_world) const;

  const IkOptions& options() const { return options_; }

 private:
  JointVector Clamp(JointVector q) const;
  bool SolveStandoff(const Pose& T_world_standoff, const JointVector& q_grasp, uint64_t seed_key, PoseResult* best,
                     std::string* failure);

  const World& world_;
  IkOptions options_;
  Kinematics kin_;         // full model: collision checks
  ChainKinematics chain_;  // grasp-frame chain only: the pose iterations (same numbers, ~4x cheaper)
  CollisionQuery collisions_;
  int site_;
  JointVector lower_, upper_;
  Eigen::Vector3d shoulder_low_, shoulder_high_;  // shoulder (arm_<side>_1) origin at the torso's limits
  double reach_m_ = 0.0;
  std::vector<ContactPair> pairs_;  // scratch
};

}  // namespace switchopt
