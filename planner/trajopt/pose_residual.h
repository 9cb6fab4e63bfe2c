// The residual of a grasping-frame pose against a target pose, and its Jacobian w.r.t. the planning joints.
//
// Rows 0-2: position difference p - p_target (m, world frame).
// Rows 3-11: vec(R - R_target) / sqrt(2), columns stacked. Its squared norm is 2(1 - cos th) = th^2 + O(th^4)
// for a rotation th between the two orientations, so it behaves like the angle (rad) for small errors and
// has an exact, singularity-free Jacobian: d vec(R)/dq_j = [w_j x R.col(0); w_j x R.col(1); w_j x R.col(2)],
// with w_j the angular Jacobian column (world frame).
#pragma once

#include <Eigen/Core>

#include "models/robot_description.h"
#include "sim/kinematics.h"

namespace switchopt {

constexpr int kPoseRows = 12;
using PoseResidual = Eigen::Matrix<double, kPoseRows, 1>;
using PoseResidualJacobian = Eigen::Matrix<double, kPoseRows, kDof>;

PoseResidual ComputePoseResidual(const Pose& T, const Pose& T_target);
// d ComputePoseResidual(T(q), T_target) / dq, for the frame Jacobian J of T at q (the target is constant).
PoseResidualJacobian ComputePoseResidualJacobian(const Pose& T, const FrameJacobian& J);

// w_pos * |position rows|^2 + w_rot * |orientation rows|^2.
double WeightedPoseCost(const PoseResidual& r, double w_pos, double w_rot);

}  // namespace switchopt
