// Pose IK: configurations of the torso + the World's arm (kArmDof = 8) that put its grasping frame
// (World::grasp_frame) at a target pose, within joint limits. The one IK of the project: the planner's
// grasp IK (planner/grasp/grasp_ik.h) runs Solve from its seeds, the executor's lift (sim/executor.cc)
// runs Step with its clearance rows stacked in, and tests use Solve to build hand-made plans.
//
// Method: Levenberg-Marquardt on the 6-D pose error (position in m; orientation as the world-frame
// rotation vector, weighted by orientation_weight_m_per_rad) with the analytic Jacobian of the grasping
// frame (ChainKinematics); steps are clamped to the joint limits, and joints pinned at a limit that the
// step pushes further out are dropped from that step. The finger joints are never solved for: they keep
// the seed's values.
// Units: metres and radians; poses are world-frame (== base_footprint).
#pragma once

#include <Eigen/Core>
#include <string>

#include "sim/chain_kinematics.h"

namespace switchopt {

struct PoseIkOptions {
  double position_tolerance_m = 1e-3;             // accepted position error of the grasping frame
  double orientation_tolerance_rad = 0.00872665;  // accepted orientation error (0.5°)
  int max_iterations = 80;                        // LM iterations per Solve
  double orientation_weight_m_per_rad = 0.2;      // error metric: metres per radian
  double initial_damping = 0.01;                  // LM damping lambda (m); adapted per step; Step's damping
  double max_step = 0.3;                          // largest change of one joint per iteration (rad or m)
  int stall_window = 10;                          // Solve stops when its weighted error did not shrink ...
  double stall_ratio = 0.5;                       // ... below this fraction over the last stall_window iterations
  std::string Validate() const;                   // "" if valid, else a one-line reason
};

// The pose error of a frame: position (m) and rotation angle (rad) between T_world_frame and target.
struct PoseError {
  double position_m = 0.0, orientation_rad = 0.0;
};
PoseError PoseErrorOf(const Pose& T_world_frame, const Pose& T_world_target);

// Linear rows stacked under the pose error in a Step, solved in the same damped least squares:
// G dq ~ target for the torso + arm step dq. For a clearance, a row is the distance's gradient (m per rad,
// or per m for the torso) and its target the distance still missing to the margin (m), so the step trades
// pose accuracy for clearance where both cannot be had.
struct StackedRows {
  Eigen::Matrix<double, Eigen::Dynamic, kArmDof> G;
  Eigen::VectorXd target;
};

// One thread's pose IK (owns a ChainKinematics; the World is shared read-only).
class PoseIk {
 public:
  // Throws std::invalid_argument for invalid options.
  explicit PoseIk(const World& world, const PoseIkOptions& options = {});

  struct Result {
    bool converged = false;               // within both tolerances
    JointVector q = JointVector::Zero();  // best configuration found (fingers as in the seed)
    PoseError error;
    int iterations = 0;
  };
  // Levenberg-Marquardt from `seed` (clamped into the limits) toward T_world_target.
  Result Solve(const Pose& T_world_target, const JointVector& seed);

  // One damped-least-squares step from q (clamped into the limits) toward T_world_target with `rows`
  // stacked under the pose error, damping initial_damping, the limits and max_step as in Solve; fingers
  // kept. For callers that recompute rows between steps (a clearance's gradient changes with q).
  JointVector Step(const JointVector& q, const Pose& T_world_target, const StackedRows& rows);

  JointVector Clamp(JointVector q) const { return q.cwiseMax(lower_).cwiseMin(upper_); }
  const PoseIkOptions& options() const { return options_; }

 private:
  PoseIkOptions options_;
  ChainKinematics chain_;  // grasp-frame chain only: same numbers as Kinematics to rounding, far cheaper
  JointVector lower_, upper_;
};

}  // namespace switchopt
