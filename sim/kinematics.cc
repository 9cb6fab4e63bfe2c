#include "sim/kinematics.h"

#include <Eigen/Geometry>

namespace switchopt {

Kinematics::Kinematics(const World& world) : world_(world), data_(world.NewData()) {
  const int nv = world.model()->nv;
  jacp_.resize(3 * nv);
  jacr_.resize(3 * nv);
  const auto& adr = world.planned_qpos();
  for (int i = 0; i < kDof; ++i) q_[i] = data_->qpos[adr[i]];
  SetConfiguration(q_);
}

void Kinematics::SetConfiguration(const JointVector& q) {
  q_ = q;
  const auto& adr = world_.planned_qpos();
  for (int i = 0; i < kDof; ++i) data_->qpos[adr[i]] = q[i];
  mj_kinematics(world_.model(), data_.get());
  com_valid_ = false;
}

void Kinematics::EnsureJacobianData() const {
  if (com_valid_) return;
  mj_comPos(world_.model(), data_.get());  // cdof and subtree_com: needed by mj_jac
  com_valid_ = true;
}

Pose SitePose(const mjData* d, int site) {
  Pose p;
  p.position = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->site_xmat + 9 * site);
  p.rotation = Eigen::Quaterniond(Eigen::Matrix3d(R)).normalized();
  return p;
}

FrameJacobian PlanningSiteJacobian(const mjModel* m, mjData* d, int site, const std::array<int, kDof>& dof,
                                   std::vector<double>* jacp, std::vector<double>* jacr) {
  mj_jacSite(m, d, jacp->data(), jacr->data(), site);
  const int nv = m->nv;
  FrameJacobian J = FrameJacobian::Zero();
  for (int c = 0; c < kDof; ++c) {
    if (dof[c] < 0) continue;
    for (int r = 0; r < 3; ++r) {
      J(r, c) = (*jacp)[r * nv + dof[c]];
      J(r + 3, c) = (*jacr)[r * nv + dof[c]];
    }
  }
  return J;
}

Pose Kinematics::FramePose(int site) const { return SitePose(data_.get(), site); }

FrameJacobian Kinematics::Jacobian(int site) const {
  EnsureJacobianData();
  return PlanningSiteJacobian(world_.model(), data_.get(), site, world_.planned_dof(), &jacp_, &jacr_);
}

Eigen::Matrix<double, 3, kDof> Kinematics::PointJacobian(int body, const Eigen::Vector3d& p_world) const {
  EnsureJacobianData();
  mj_jac(world_.model(), data_.get(), jacp_.data(), nullptr, p_world.data(), body);
  const int nv = world_.model()->nv;
  Eigen::Matrix<double, 3, kDof> J;
  const auto& dof = world_.planned_dof();
  for (int c = 0; c < kDof; ++c)
    for (int r = 0; r < 3; ++r) J(r, c) = jacp_[r * nv + dof[c]];
  return J;
}

}  // namespace switchopt
