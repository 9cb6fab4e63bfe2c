#include "planner/trajopt/pose_residual.h"

#include <cmath>

namespace switchopt {

PoseResidual ComputePoseResidual(const Pose& T, const Pose& T_target) {
  PoseResidual r;
  r.head<3>() = T.position - T_target.position;
  const Eigen::Matrix3d dR = (T.rotation.toRotationMatrix() - T_target.rotation.toRotationMatrix()) / std::sqrt(2.0);
  for (int c = 0; c < 3; ++c) r.segment<3>(3 + 3 * c) = dR.col(c);
  return r;
}

PoseResidualJacobian ComputePoseResidualJacobian(const Pose& T, const FrameJacobian& J) {
  PoseResidualJacobian out;
  const Eigen::Matrix3d R = T.rotation.toRotationMatrix();
  for (int j = 0; j < kDof; ++j) {
    out.block<3, 1>(0, j) = J.block<3, 1>(0, j);
    const Eigen::Vector3d w = J.block<3, 1>(3, j);
    for (int c = 0; c < 3; ++c) out.block<3, 1>(3 + 3 * c, j) = w.cross(R.col(c)) / std::sqrt(2.0);
  }
  return out;
}

double WeightedPoseCost(const PoseResidual& r, double w_pos, double w_rot) {
  return w_pos * r.head<3>().squaredNorm() + w_rot * r.tail<9>().squaredNorm();
}

}  // namespace switchopt
