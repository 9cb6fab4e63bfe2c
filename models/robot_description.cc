#include "models/robot_description.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace switchopt {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Keeps urdfdom's first error message (it reports through console_bridge, several lines) so the caller's
// single error line can say what was wrong.
class FirstErrorRecorder : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
  }
  std::string first_error;
};

Pose ToPose(const urdf::Pose& p) {
  Pose out;
  out.position = {p.position.x, p.position.y, p.position.z};
  double w, x, y, z;
  p.rotation.getQuaternion(x, y, z, w);
  out.rotation = Eigen::Quaterniond(w, x, y, z).normalized();
  return out;
}

CollisionShape ToShape(const urdf::Collision& c, const std::string& link_name, int index) {
  CollisionShape s;
  s.name = c.name.empty() ? link_name + "/" + std::to_string(index) : c.name;
  s.T_link_shape = ToPose(c.origin);
  if (!c.geometry) throw std::runtime_error("link '" + link_name + "' has a collision without geometry");
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      auto b = std::dynamic_pointer_cast<urdf::Box>(c.geometry);
      s.type = ShapeType::kBox;
      s.box_size_m = {b->dim.x, b->dim.y, b->dim.z};
      break;
    }
    case urdf::Geometry::CYLINDER: {
      auto cyl = std::dynamic_pointer_cast<urdf::Cylinder>(c.geometry);
      s.type = EndsWith(s.name, "_capsule") ? ShapeType::kCapsule : ShapeType::kCylinder;
      s.radius_m = cyl->radius;
      s.length_m = cyl->length;
      break;
    }
    case urdf::Geometry::SPHERE: {
      s.type = ShapeType::kSphere;
      s.radius_m = std::dynamic_pointer_cast<urdf::Sphere>(c.geometry)->radius;
      break;
    }
    default:
      throw std::runtime_error("link '" + link_name + "': mesh collision geometry is not supported (use primitives)");
  }
  return s;
}

Link ToLink(const urdf::Link& l) {
  Link out;
  out.name = l.name;
  if (l.inertial) {
    out.mass_kg = l.inertial->mass;
    out.inertia_diag = {l.inertial->ixx, l.inertial->iyy, l.inertial->izz};
  }
  int index = 0;
  for (const auto& c : l.collision_array) out.shapes.push_back(ToShape(*c, l.name, index++));
  return out;
}

Joint ToJoint(const urdf::Joint& j) {
  Joint out;
  out.name = j.name;
  out.parent_link = j.parent_link_name;
  out.child_link = j.child_link_name;
  out.T_parent_joint = ToPose(j.parent_to_joint_origin_transform);
  switch (j.type) {
    case urdf::Joint::FIXED: out.type = JointType::kFixed; return out;
    case urdf::Joint::REVOLUTE: out.type = JointType::kRevolute; break;
    case urdf::Joint::PRISMATIC: out.type = JointType::kPrismatic; break;
    default: throw std::runtime_error("joint '" + j.name + "': only fixed, revolute and prismatic joints are supported");
  }
  out.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
  if (out.axis.norm() < 1e-9) throw std::runtime_error("joint '" + j.name + "' has a zero axis");
  out.axis.normalize();
  if (!j.limits) throw std::runtime_error("joint '" + j.name + "' has no <limit>");
  out.lower = j.limits->lower;
  out.upper = j.limits->upper;
  out.max_velocity = j.limits->velocity;
  out.max_effort = j.limits->effort;
  if (!(out.lower < out.upper) || !(out.max_velocity > 0))
    throw std::runtime_error("joint '" + j.name + "' has an empty range or a non-positive velocity limit");
  return out;
}

}  // namespace

const Joint* RobotDescription::FindJoint(const std::string& joint_name) const {
  for (const Joint& j : joints)
    if (j.name == joint_name) return &j;
  return nullptr;
}

const Link* RobotDescription::FindLink(const std::string& link_name) const {
  for (const Link& l : links)
    if (l.name == link_name) return &l;
  return nullptr;
}

std::vector<const Joint*> RobotDescription::ChildJoints(const std::string& link_name) const {
  std::vector<const Joint*> out;
  for (const Joint& j : joints)
    if (j.parent_link == link_name) out.push_back(&j);
  return out;
}

RobotDescription ParseRobotDescription(const std::string& urdf_xml) {
  FirstErrorRecorder recorder;
  console_bridge::useOutputHandler(&recorder);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    std::string reason = recorder.first_error.empty() ? "urdfdom could not parse it" : recorder.first_error;
    for (char& c : reason)
      if (c == '\n') c = ' ';
    throw std::runtime_error("malformed URDF: " + reason);
  }
  if (!model->getRoot()) throw std::runtime_error("URDF has no root link");
  RobotDescription out;
  out.name = model->getName();
  out.root_link = model->getRoot()->name;
  // Depth-first from the root, so every parent precedes its children.
  std::function<void(const urdf::Link&)> visit = [&](const urdf::Link& l) {
    out.links.push_back(ToLink(l));
    for (const auto& child : l.child_links) {
      out.joints.push_back(ToJoint(*child->parent_joint));
      visit(*child);
    }
  };
  visit(*model->getRoot());
  return out;
}

RobotDescription LoadRobotDescription(const std::string& urdf_path) {
  std::ifstream in(urdf_path);
  if (!in) throw std::runtime_error("cannot read URDF file '" + urdf_path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return ParseRobotDescription(ss.str());
  } catch (const std::exception& e) {
    throw std::runtime_error(urdf_path + ": " + e.what());
  }
}

std::string DataDirectory() {
  const char* env = std::getenv("SWITCHOPT_DATA_DIR");
  return (env && *env) ? std::string(env) : std::string(SWITCHOPT_DATA_DIR);
}

std::string DefaultUrdfPath() { return DataDirectory() + "/models/tiago_dual.urdf"; }

}  // namespace switchopt
