// RobotDescription: the robot's kinematic tree as read from a URDF with urdfdom.
//
// Units: metres, radians, kilograms. Every pose is T_parent_child: the child frame expressed in its
// parent link's frame (URDF convention: a joint frame is its child link's frame).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace switchopt {

// A rigid transform: position (m) and unit quaternion.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

enum class ShapeType { kBox, kCylinder, kCapsule, kSphere };

// One collision primitive of a link, in the link frame. A cylinder or capsule lies along the shape's z axis.
// Capsules are URDF cylinders whose <collision> name ends in "_capsule" (URDF has no capsule primitive).
struct CollisionShape {
  std::string name;
  ShapeType type = ShapeType::kBox;
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();  // kBox: full extents (x, y, z)
  double radius_m = 0.0;                                 // kCylinder, kCapsule, kSphere
  double length_m = 0.0;                                 // kCylinder: height; kCapsule: segment length
  Pose T_link_shape;
};

struct Link {
  std::string name;
  double mass_kg = 0.0;                                   // 0: no <inertial>
  Eigen::Vector3d inertia_diag = Eigen::Vector3d::Zero();  // kg m^2, principal moments at the link origin
  std::vector<CollisionShape> shapes;
};

enum class JointType { kFixed, kRevolute, kPrismatic };

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  std::string parent_link;
  std::string child_link;
  Pose T_parent_joint;                                 // joint frame == child link frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();     // unit, in the joint frame
  double lower = 0.0, upper = 0.0;                     // rad or m
  double max_velocity = 0.0;                           // rad/s or m/s
  double max_effort = 0.0;                             // N m or N
};

struct RobotDescription {
  std::string name;
  std::string root_link;
  std::vector<Link> links;    // in tree order: a parent before its children
  std::vector<Joint> joints;  // joints[i] ends at links[i + 1]

  const Joint* FindJoint(const std::string& joint_name) const;  // nullptr if absent
  const Link* FindLink(const std::string& link_name) const;     // nullptr if absent
  // Joints whose parent is `link_name`, in file order.
  std::vector<const Joint*> ChildJoints(const std::string& link_name) const;
};

// Parses URDF text; throws std::runtime_error with a one-line reason on malformed input
// (XML errors, missing limits on a moving joint, unsupported geometry such as meshes).
RobotDescription ParseRobotDescription(const std::string& urdf_xml);
// Reads and parses a URDF file; throws std::runtime_error naming the file on failure.
RobotDescription LoadRobotDescription(const std::string& urdf_path);

// The project's own TIAGo++ URDF shipped in models/ (found through DataDirectory()).
std::string DefaultUrdfPath();
// The project's data root: $SWITCHOPT_DATA_DIR if set, else the source tree this binary was built from.
std::string DataDirectory();

}  // namespace switchopt
