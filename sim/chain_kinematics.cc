#include "sim/chain_kinematics.h"

#include <stdexcept>

namespace switchopt {

ChainKinematics::ChainKinematics(const World& world)
    : model_(world.grasp_chain_model()), data_(mj_makeData(model_)) {
  site_ = mj_name2id(model_, mjOBJ_SITE, world.grasp_frame().c_str());
  if (site_ < 0) throw std::runtime_error("grasp chain model has no frame " + world.grasp_frame());
  const auto& names = world.group().joint_names;
  for (int i = 0; i < kDof; ++i) {
    const int j = mj_name2id(model_, mjOBJ_JOINT, names[i].c_str());
    qpos_[i] = j < 0 ? -1 : model_->jnt_qposadr[j];
    dof_[i] = j < 0 ? -1 : model_->jnt_dofadr[j];
  }
  jacp_.resize(3 * model_->nv);
  jacr_.resize(3 * model_->nv);
  SetConfiguration(world.start_configuration());
}

void ChainKinematics::SetConfiguration(const JointVector& q) {
  for (int i = 0; i < kDof; ++i)
    if (qpos_[i] >= 0) data_->qpos[qpos_[i]] = q[i];
  mj_kinematics(model_, data_.get());
  com_valid_ = false;
}

Pose ChainKinematics::FramePose() const { return SitePose(data_.get(), site_); }

FrameJacobian ChainKinematics::Jacobian() const {
  if (!com_valid_) {
    mj_comPos(model_, data_.get());  // cdof and subtree_com: needed by mj_jac
    com_valid_ = true;
  }
  return PlanningSiteJacobian(model_, data_.get(), site_, dof_, &jacp_, &jacr_);
}

}  // namespace switchopt
