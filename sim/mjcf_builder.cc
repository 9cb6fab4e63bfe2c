#include "sim/mjcf_builder.h"

#include <algorithm>
#include <iomanip>
#include <set>
#include <sstream>
#include <stdexcept>

#include "models/tiago_setup.h"

namespace switchopt {
namespace {

std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << std::setprecision(9) << v.x() << " " << v.y() << " " << v.z();
  return s.str();
}

std::string PoseAttrs(const Pose& p) {
  const Eigen::Quaterniond& q = p.rotation;
  std::ostringstream s;
  s << std::setprecision(9) << "pos=\"" << Vec(p.position) << "\" quat=\"" << q.w() << " " << q.x() << " "
    << q.y() << " " << q.z() << "\"";
  return s.str();
}

// Finger pads: rubber friction with torsional friction (condim 4), and contacts stiffer than MuJoCo's
// default time constant (0.02 s, relative to the contact's effective mass): with the default, a 10 N
// squeeze sinks ~7 mm into a 16 g marker and squirts it out. 0.006 s is 3 physics steps (stable at the
// 2 ms timestep); solmix makes the pad's value win the pair's mix.
constexpr const char* kFingerPadContact = " friction=\"1.5 0.02 0.001\" condim=\"4\" solref=\"0.006 1\" solmix=\"1000\"";

std::string GeomRgba(const std::string& link_name) {
  if (link_name.find("finger") != std::string::npos) return "0.15 0.15 0.15 1";
  if (link_name.find("gripper") != std::string::npos) return "0.25 0.25 0.28 1";
  if (link_name.find("arm_") != std::string::npos) return "0.78 0.79 0.80 1";
  return "0.93 0.93 0.93 1";
}

void EmitGeom(std::ostringstream& out, const CollisionShape& s, const std::string& link_name) {
  out << "<geom name=\"" << s.name << "\" " << PoseAttrs(s.T_link_shape) << " contype=\"1\" conaffinity=\"2\" mass=\"0\" rgba=\""
      << GeomRgba(link_name) << "\"";
  if (link_name.find("finger") != std::string::npos) out << kFingerPadContact;
  switch (s.type) {
    case ShapeType::kBox: out << " type=\"box\" size=\"" << Vec(s.box_size_m / 2) << "\""; break;
    case ShapeType::kCylinder: out << " type=\"cylinder\" size=\"" << s.radius_m << " " << s.length_m / 2 << "\""; break;
    case ShapeType::kCapsule: out << " type=\"capsule\" size=\"" << s.radius_m << " " << s.length_m / 2 << "\""; break;
    case ShapeType::kSphere: out << " type=\"sphere\" size=\"" << s.radius_m << "\""; break;
  }
  out << "/>\n";
}

void EmitJoint(std::ostringstream& out, const Joint& j) {
  const ServoGains g = ServoGainsFor(j.name);
  out << "<joint name=\"" << j.name << "\" type=\"" << (j.type == JointType::kRevolute ? "hinge" : "slide")
      << "\" axis=\"" << Vec(j.axis) << "\" range=\"" << j.lower << " " << j.upper << "\" damping=\"" << g.damping
      << "\" armature=\"" << g.armature << "\"/>\n";
}

// Which links EmitBody writes, and with which parts.
struct BodyFilter {
  const std::set<std::string>* links = nullptr;  // nullptr: every link
  bool geoms = true;
  bool Keeps(const std::string& link) const { return !links || links->count(link) > 0; }
};

void EmitBody(std::ostringstream& out, const RobotDescription& robot, const Link& link, const Joint* parent_joint,
              const BodyFilter& filter) {
  out << "<body name=\"" << link.name << "\"";
  if (parent_joint) out << " " << PoseAttrs(parent_joint->T_parent_joint);
  out << ">\n";
  if (parent_joint && parent_joint->type != JointType::kFixed) EmitJoint(out, *parent_joint);
  if (link.mass_kg > 0)
    out << "<inertial pos=\"0 0 0\" mass=\"" << link.mass_kg << "\" diaginertia=\"" << Vec(link.inertia_diag)
        << "\"/>\n";
  out << "<site name=\"" << link.name << "\" size=\"0.005\" group=\"5\"/>\n";
  if (filter.geoms)
    for (const CollisionShape& s : link.shapes) EmitGeom(out, s, link.name);
  for (const Joint* j : robot.ChildJoints(link.name))
    if (filter.Keeps(j->child_link)) EmitBody(out, robot, *robot.FindLink(j->child_link), j, filter);
  out << "</body>\n";
}

void EmitSelfPairs(std::ostringstream& out, const RobotDescription& robot, const std::vector<SelfCollisionRule>& rules) {
  std::set<std::pair<std::string, std::string>> pairs;
  for (const SelfCollisionRule& rule : rules)
    for (const std::string& a : rule.moving)
      for (const std::string& b : rule.against) {
        const Link* la = robot.FindLink(a);
        const Link* lb = robot.FindLink(b);
        if (!la || !lb) continue;
        for (const CollisionShape& sa : la->shapes)
          for (const CollisionShape& sb : lb->shapes) pairs.insert({sa.name, sb.name});
      }
  out << "<contact>\n";
  for (const auto& [a, b] : pairs) out << "<pair geom1=\"" << a << "\" geom2=\"" << b << "\"/>\n";
  out << "</contact>\n";
}

void EmitActuators(std::ostringstream& out, const RobotDescription& robot) {
  out << "<actuator>\n";
  for (const Joint& j : robot.joints) {
    if (j.type == JointType::kFixed) continue;
    out << "<position name=\"" << j.name << "\" joint=\"" << j.name << "\" kp=\"" << ServoGainsFor(j.name).kp
        << "\" ctrlrange=\"" << j.lower << " " << j.upper << "\" forcerange=\"" << -j.max_effort << " "
        << j.max_effort << "\"/>\n";
  }
  out << "</actuator>\n";
}

}  // namespace

std::string BuildRobotSceneMjcf(const RobotDescription& robot, const std::string& scene_file_name,
                               const std::vector<SelfCollisionRule>& self_collision_rules) {
  std::ostringstream out;
  out << "<mujoco model=\"" << robot.name << "_scene\">\n"
      << "<compiler angle=\"radian\" autolimits=\"true\"/>\n"
      << "<option timestep=\"0.002\" cone=\"elliptic\" impratio=\"5\"><flag multiccd=\"enable\"/></option>\n"
      << "<size nconmax=\"400\" njmax=\"1000\"/>\n"
      << "<visual><global offwidth=\"1920\" offheight=\"1080\"/><quality shadowsize=\"4096\"/></visual>\n"
      << "<include file=\"" << scene_file_name << "\"/>\n"
      << "<worldbody>\n"
      << "<light name=\"sun\" pos=\"0.5 -1.0 3.0\" dir=\"-0.1 0.3 -1\" directional=\"true\" diffuse=\"0.7 0.7 0.7\"/>\n"
      << "<geom name=\"floor\" type=\"plane\" size=\"4 4 0.05\" rgba=\"0.82 0.84 0.86 1\"/>\n";
  EmitBody(out, robot, *robot.FindLink(robot.root_link), nullptr, BodyFilter{});
  out << "</worldbody>\n";
  EmitSelfPairs(out, robot, self_collision_rules);
  EmitActuators(out, robot);
  out << "</mujoco>\n";
  return out.str();
}

std::string BuildFrameChainMjcf(const RobotDescription& robot, const std::string& tip_link) {
  if (!robot.FindLink(tip_link)) throw std::invalid_argument("robot has no link '" + tip_link + "'");
  std::set<std::string> chain = {tip_link};
  for (std::string link = tip_link; link != robot.root_link;) {
    const auto parent = std::find_if(robot.joints.begin(), robot.joints.end(),
                                     [&](const Joint& j) { return j.child_link == link; });
    if (parent == robot.joints.end()) throw std::invalid_argument("link '" + link + "' has no parent joint");
    link = parent->parent_link;
    chain.insert(link);
  }
  std::ostringstream out;
  // Massless links on the chain are fine here: the model is never stepped.
  out << "<mujoco model=\"" << robot.name << "_chain\">\n"
      << "<compiler angle=\"radian\" autolimits=\"true\" boundmass=\"1e-6\" boundinertia=\"1e-9\"/>\n"
      << "<worldbody>\n";
  BodyFilter filter;
  filter.links = &chain;
  filter.geoms = false;
  EmitBody(out, robot, *robot.FindLink(robot.root_link), nullptr, filter);
  out << "</worldbody>\n</mujoco>\n";
  return out.str();
}

}  // namespace switchopt
