#include "planner/grasp/gripper_model.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "models/tiago_setup.h"
#include "models/pose_math.h"

namespace switchopt {
namespace {

// T_root_link of every link, with the given joint values (others at 0). Only relative poses of the
// gripper's links are used, so the arm's (zero) configuration does not matter.
std::map<std::string, Pose> LinkPoses(const RobotDescription& robot, const std::map<std::string, double>& q) {
  std::map<std::string, Pose> T;
  T[robot.root_link] = Pose{};
  for (const Joint& j : robot.joints) {  // parents precede children
    const auto parent = T.find(j.parent_link);
    if (parent == T.end()) continue;
    const auto it = q.find(j.name);
    const double v = it == q.end() ? 0.0 : it->second;
    Pose motion;
    if (j.type == JointType::kPrismatic) motion.position = j.axis * v;
    if (j.type == JointType::kRevolute) motion.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(v, j.axis));
    T[j.child_link] = Compose(Compose(parent->second, j.T_parent_joint), motion);
  }
  return T;
}

}  // namespace

GripperModel::GripperModel(const RobotDescription& robot, const PlanningGroup& group) : group_(group) {
  const auto& names = group.joint_names;
  for (int i = kFingerIndex0; i < kDof; ++i) {
    const Joint* j = robot.FindJoint(names[i]);
    if (!j) throw std::runtime_error("robot description has no finger joint '" + names[i] + "'");
    max_travel_m_ = i == kFingerIndex0 ? j->upper : std::min(max_travel_m_, j->upper);
  }
  if (!(max_travel_m_ > 0)) throw std::runtime_error("the finger joints have no travel");
  if (!robot.FindLink(group.grasp_frame)) throw std::runtime_error("robot description has no " + group.grasp_frame);
  closed_ = CapsulesAt(robot, 0.0);
  open_ = CapsulesAt(robot, max_travel_m_);
  const std::vector<Capsule>& caps = closed_;
  if (caps.empty()) throw std::runtime_error("the gripper links carry no collision capsules");
  pad_x_min_ = pad_z_min_ = 1e9;
  pad_x_max_ = pad_z_max_ = palm_face_x_ = -1e9;
  for (const Capsule& c : caps) {
    const double r = c.radius_m;
    if (c.finger) {
      pad_x_min_ = std::min({pad_x_min_, c.a.x() - r, c.b.x() - r});
      pad_x_max_ = std::max({pad_x_max_, c.a.x() + r, c.b.x() + r});
      pad_z_min_ = std::min({pad_z_min_, c.a.z() - r, c.b.z() - r});
      pad_z_max_ = std::max({pad_z_max_, c.a.z() + r, c.b.z() + r});
    } else {
      palm_face_x_ = std::max({palm_face_x_, c.a.x() + r, c.b.x() + r});
    }
  }
}

std::vector<Capsule> GripperModel::Capsules(double finger_travel_m) const {
  if (!(finger_travel_m >= 0.0 && finger_travel_m <= max_travel_m_ + 1e-12))
    throw std::invalid_argument("finger travel outside the joint range");
  const double s = finger_travel_m / max_travel_m_;
  std::vector<Capsule> out = closed_;
  for (size_t i = 0; i < out.size(); ++i) {
    out[i].a += s * (open_[i].a - closed_[i].a);
    out[i].b += s * (open_[i].b - closed_[i].b);
  }
  return out;
}

std::vector<Capsule> GripperModel::CapsulesAt(const RobotDescription& robot, double finger_travel_m) const {
  const auto& names = group_.joint_names;
  std::map<std::string, double> q;
  for (int i = kFingerIndex0; i < kDof; ++i) q[names[i]] = finger_travel_m;
  const auto T = LinkPoses(robot, q);
  const Pose T_grasp_root = Inverse(T.at(group_.grasp_frame));
  std::vector<Capsule> out;
  for (const std::string& link_name : group_.gripper_links) {
    const Link* link = robot.FindLink(link_name);
    if (!link || !T.count(link_name)) throw std::runtime_error("robot description has no gripper link '" + link_name + "'");
    const Pose T_grasp_link = Compose(T_grasp_root, T.at(link_name));
    const bool finger = link_name.find("finger") != std::string::npos;
    for (const CollisionShape& s : link->shapes) {
      if (s.type != ShapeType::kCapsule)
        throw std::runtime_error("gripper link '" + link_name + "' has a non-capsule collision shape '" + s.name + "'");
      const Pose T_grasp_shape = Compose(T_grasp_link, s.T_link_shape);
      const Eigen::Vector3d half = T_grasp_shape.rotation * Eigen::Vector3d(0, 0, 0.5 * s.length_m);
      out.push_back({T_grasp_shape.position - half, T_grasp_shape.position + half, s.radius_m, finger});
    }
  }
  return out;
}

}  // namespace switchopt
