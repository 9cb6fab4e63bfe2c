#include "sim/chain_kinematics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace switchopt {
namespace {

Eigen::Quaterniond Quat(const mjtNum* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized(); }

}  // namespace

ChainKinematics::ChainKinematics(const World& world) {
  const mjModel* m = world.grasp_chain_model();
  const int site = mj_name2id(m, mjOBJ_SITE, world.grasp_frame().c_str());
  if (site < 0) throw std::runtime_error("grasp chain model has no frame " + world.grasp_frame());
  std::vector<int> bodies;  // tip first
  for (int b = m->site_bodyid[site]; b > 0; b = m->body_parentid[b]) bodies.push_back(b);
  std::reverse(bodies.begin(), bodies.end());
  const auto& names = world.group().joint_names;
  // A rigid body's fixed transform is composed into the next jointed body's (or, after the last joint, the
  // site's) here once instead of at every configuration: (p, r) is the rigid stretch since the last joint.
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
  for (int b : bodies) {
    const Eigen::Vector3d pos = p + r * Eigen::Vector3d(m->body_pos + 3 * b);
    const Eigen::Quaterniond quat = (r * Quat(m->body_quat + 4 * b)).normalized();
    if (m->body_jntnum[b] > 1) throw std::runtime_error("grasp chain: body with more than one joint");
    if (m->body_jntnum[b] == 0) {
      p = pos;
      r = quat;
      continue;
    }
    const int j = m->body_jntadr[b];
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE)
      throw std::runtime_error("grasp chain: joint neither hinge nor slide");
    Joint joint;
    joint.pos = pos;
    joint.quat = quat;
    joint.hinge = m->jnt_type[j] == mjJNT_HINGE;
    joint.axis = Eigen::Vector3d(m->jnt_axis + 3 * j).normalized();
    // URDF puts a joint at its child link's origin (BuildFrameChainMjcf keeps it there), so a joint turns
    // or slides its body about the body's own origin: what SetConfiguration composes.
    if (!Eigen::Vector3d(m->jnt_pos + 3 * j).isZero(0.0))
      throw std::runtime_error("grasp chain: joint off its body's origin");
    joint.qpos0 = m->qpos0[m->jnt_qposadr[j]];
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    for (int i = 0; i < kDof && name; ++i)
      if (names[i] == name) joint.planning = i;
    joints_.push_back(joint);
    p = Eigen::Vector3d::Zero();
    r = Eigen::Quaterniond::Identity();
  }
  site_pos_ = p + r * Eigen::Vector3d(m->site_pos + 3 * site);
  site_quat_ = (r * Quat(m->site_quat + 4 * site)).normalized();
  SetConfiguration(world.start_configuration());
}

void ChainKinematics::SetConfiguration(const JointVector& q) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
  for (Joint& j : joints_) {
    p += r * j.pos;
    r = r * j.quat;
    const double value = (j.planning >= 0 ? q[j.planning] : j.qpos0) - j.qpos0;
    j.axis_world = r * j.axis;
    if (j.hinge) {  // the body turns about the axis through its origin
      const double half = 0.5 * value, s = std::sin(half);
      r = r * Eigen::Quaterniond(std::cos(half), s * j.axis.x(), s * j.axis.y(), s * j.axis.z());
    } else {
      p += value * j.axis_world;
    }
    j.anchor_world = p;
  }
  frame_.position = p + r * site_pos_;
  frame_.rotation = (r * site_quat_).normalized();
}

Pose ChainKinematics::FramePose() const { return frame_; }

FrameJacobian ChainKinematics::Jacobian() const {
  FrameJacobian J = FrameJacobian::Zero();
  for (const Joint& j : joints_) {
    if (j.planning < 0) continue;
    if (j.hinge) {
      J.col(j.planning).head<3>() = j.axis_world.cross(frame_.position - j.anchor_world);
      J.col(j.planning).tail<3>() = j.axis_world;
    } else {
      J.col(j.planning).head<3>() = j.axis_world;
    }
  }
  return J;
}

}  // namespace switchopt
