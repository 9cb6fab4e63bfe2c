#include "models/robot_description.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "models/input_error.h"
#include "models/tiago_setup.h"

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

// A robot is a few metres across: anything larger, or not finite, is a typo that would otherwise reach
// MuJoCo's compiler (which reports it as a scene error) or the planner (which would never converge).
constexpr double kMaxRobotExtentM = 10.0;

void CheckLength(double v, const std::string& where, const std::string& what) {
  if (!(std::isfinite(v) && v > 0 && v <= kMaxRobotExtentM))
    throw InputError(where + ": " + what + " " + std::to_string(v) + " is not in (0, " +
                     std::to_string(static_cast<int>(kMaxRobotExtentM)) + "] m");
}

void CheckOrigin(const urdf::Pose& p, const std::string& where) {
  for (double v : {p.position.x, p.position.y, p.position.z})
    if (!(std::isfinite(v) && std::abs(v) <= kMaxRobotExtentM))
      throw InputError(where + ": origin xyz is not finite or beyond " + std::to_string(static_cast<int>(kMaxRobotExtentM)) + " m");
  for (double v : {p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w})
    if (!std::isfinite(v)) throw InputError(where + ": origin rpy is not finite");
}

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
  const std::string where = "link '" + link_name + "' collision '" + s.name + "'";
  CheckOrigin(c.origin, where);
  s.T_link_shape = ToPose(c.origin);
  if (!c.geometry) throw InputError("link '" + link_name + "' has a collision without geometry");
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      auto b = std::dynamic_pointer_cast<urdf::Box>(c.geometry);
      s.type = ShapeType::kBox;
      s.box_size_m = {b->dim.x, b->dim.y, b->dim.z};
      for (int k = 0; k < 3; ++k) CheckLength(s.box_size_m[k], where, "box size");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      auto cyl = std::dynamic_pointer_cast<urdf::Cylinder>(c.geometry);
      s.type = EndsWith(s.name, "_capsule") ? ShapeType::kCapsule : ShapeType::kCylinder;
      s.radius_m = cyl->radius;
      s.length_m = cyl->length;
      CheckLength(s.radius_m, where, "radius");
      CheckLength(s.length_m, where, "length");
      break;
    }
    case urdf::Geometry::SPHERE: {
      s.type = ShapeType::kSphere;
      s.radius_m = std::dynamic_pointer_cast<urdf::Sphere>(c.geometry)->radius;
      CheckLength(s.radius_m, where, "radius");
      break;
    }
    default:
      throw InputError("link '" + link_name + "': mesh collision geometry is not supported (use primitives)");
  }
  return s;
}

Link ToLink(const urdf::Link& l) {
  Link out;
  out.name = l.name;
  if (l.inertial) {
    for (double v : {l.inertial->mass, l.inertial->ixx, l.inertial->iyy, l.inertial->izz})
      if (!(std::isfinite(v) && v >= 0 && v < 1e6)) throw InputError("link '" + l.name + "': inertial value not in [0, 1e6)");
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
  CheckOrigin(j.parent_to_joint_origin_transform, "joint '" + j.name + "'");
  out.T_parent_joint = ToPose(j.parent_to_joint_origin_transform);
  switch (j.type) {
    case urdf::Joint::FIXED: out.type = JointType::kFixed; return out;
    case urdf::Joint::REVOLUTE: out.type = JointType::kRevolute; break;
    case urdf::Joint::PRISMATIC: out.type = JointType::kPrismatic; break;
    default: throw InputError("joint '" + j.name + "': only fixed, revolute and prismatic joints are supported");
  }
  out.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
  if (!(out.axis.norm() >= 1e-9) || !std::isfinite(out.axis.norm()))
    throw InputError("joint '" + j.name + "' has a zero or non-finite axis");
  out.axis.normalize();
  if (!j.limits) throw InputError("joint '" + j.name + "' has no <limit>");
  out.lower = j.limits->lower;
  out.upper = j.limits->upper;
  out.max_velocity = j.limits->velocity;
  out.max_effort = j.limits->effort;
  if (!(out.lower < out.upper) || !(out.max_velocity > 0))
    throw InputError("joint '" + j.name + "' has an empty range or a non-positive velocity limit");
  if (!std::isfinite(out.lower) || !std::isfinite(out.upper) || !std::isfinite(out.max_velocity) ||
      !std::isfinite(out.max_effort) || out.max_effort < 0)
    throw InputError("joint '" + j.name + "' has a non-finite limit or a negative effort limit");
  return out;
}

// Every planning joint of both arms must exist and move: the planner indexes them by name.
void CheckPlanningGroup(const RobotDescription& robot) {
  for (Arm arm : {Arm::kRight, Arm::kLeft})
    for (const std::string& name : PlanningGroupFor(arm).joint_names) {
      const Joint* j = robot.FindJoint(name);
      if (!j) throw InputError("no planning joint '" + name + "'");
      if (j->type == JointType::kFixed) throw InputError("planning joint '" + name + "' is fixed");
    }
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
    throw InputError("malformed URDF: " + reason);
  }
  if (!model->getRoot()) throw InputError("URDF has no root link");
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
  if (!in) throw InputError("cannot read URDF file '" + urdf_path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    RobotDescription robot = ParseRobotDescription(ss.str());
    CheckPlanningGroup(robot);
    return robot;
  } catch (const std::exception& e) {
    throw InputError("URDF '" + urdf_path + "': " + e.what());
  }
}

std::string DataDirectory() {
  const char* env = std::getenv("SWITCHOPT_DATA_DIR");
  return (env && *env) ? std::string(env) : std::string(SWITCHOPT_DATA_DIR);
}

std::string DefaultUrdfPath() { return DataDirectory() + "/models/tiago_dual.urdf"; }

}  // namespace switchopt
