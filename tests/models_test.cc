// RobotDescription: the project's URDF parses with the published joint numbers; bad URDFs are rejected.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "models/robot_description.h"
#include "models/tiago_setup.h"

namespace switchopt {
namespace {

TEST(RobotDescription, ParsesProjectUrdf) {
  const RobotDescription robot = LoadRobotDescription(DefaultUrdfPath());
  EXPECT_EQ(robot.root_link, "base_footprint");
  for (const std::string& name : RightArm().joint_names) EXPECT_NE(robot.FindJoint(name), nullptr) << name;
  const Joint* torso = robot.FindJoint("torso_lift_joint");
  EXPECT_EQ(torso->type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(torso->upper, 0.35);
  EXPECT_DOUBLE_EQ(torso->max_velocity, 0.07);
  const Joint* a3 = robot.FindJoint("arm_right_3_joint");
  EXPECT_NEAR(a3->lower, -0.785398, 1e-9);
  EXPECT_NEAR(a3->upper, 3.926991, 1e-9);
  EXPECT_NEAR(robot.FindJoint("arm_right_6_joint")->upper, 1.413717, 1e-9);  // wrist-2010 with F/T
  EXPECT_EQ(robot.FindJoint("gripper_right_left_finger_joint")->axis, Eigen::Vector3d(-1, 0, 0));
}

TEST(RobotDescription, MovingLinksUseOnlyCapsulesAndSpheres) {
  // MuJoCo 2.2.2's box-box distance is wrong: everything that moves relative to the scene boxes must be
  // a capsule or sphere. The torso is the only exception (boxes), and it never nears the table.
  const RobotDescription robot = LoadRobotDescription(DefaultUrdfPath());
  for (const Link& link : robot.links) {
    const bool arm_or_head = link.name.find("arm_") == 0 || link.name.find("gripper_") == 0 ||
                             link.name.find("head_") == 0 || link.name.find("wrist_") == 0;
    if (!arm_or_head) continue;
    for (const CollisionShape& s : link.shapes)
      EXPECT_TRUE(s.type == ShapeType::kCapsule || s.type == ShapeType::kSphere) << s.name;
  }
}

// A PAL finger is a 0.01 x 0.05 x 0.11 box; as capsules (MuJoCo 2.2.2's box distances are wrong) it must
// stay solid across its 5 cm width: rods whose surfaces touch, from one pad edge to the other. With gaps,
// an object centred on the pad is never squeezed and an obstacle can slip between the rods.
TEST(RobotDescription, FingerPadsAreSolidAcrossTheirWidth) {
  const RobotDescription robot = LoadRobotDescription(DefaultUrdfPath());
  int fingers = 0;
  for (const Link& link : robot.links) {
    if (link.name.find("finger_link") == std::string::npos) continue;
    ++fingers;
    std::vector<double> across;  // rod centres along the pad width (the finger link's y)
    for (const CollisionShape& s : link.shapes) {
      ASSERT_EQ(s.type, ShapeType::kCapsule) << s.name;
      EXPECT_NEAR(s.radius_m, 0.005, 1e-12) << s.name;
      across.push_back(s.T_link_shape.position.y());
    }
    std::sort(across.begin(), across.end());
    ASSERT_GE(across.size(), 2u) << link.name;
    EXPECT_NEAR(across.front() - 0.005, -0.025, 1e-9) << link.name;
    EXPECT_NEAR(across.back() + 0.005, 0.025, 1e-9) << link.name;
    for (size_t i = 1; i < across.size(); ++i)
      EXPECT_LE(across[i] - across[i - 1], 2 * 0.005 + 1e-9) << link.name << ": a gap between rods";
  }
  EXPECT_EQ(fingers, 4);
}

TEST(RobotDescription, TreeOrderParentsFirst) {
  const RobotDescription robot = LoadRobotDescription(DefaultUrdfPath());
  ASSERT_EQ(robot.links.size(), robot.joints.size() + 1);
  for (size_t i = 0; i < robot.joints.size(); ++i) {
    EXPECT_EQ(robot.joints[i].child_link, robot.links[i + 1].name);
    bool parent_seen = false;
    for (size_t k = 0; k <= i; ++k) parent_seen |= robot.links[k].name == robot.joints[i].parent_link;
    EXPECT_TRUE(parent_seen) << robot.joints[i].name;
  }
}

TEST(RobotDescription, RejectsMalformedXml) {
  EXPECT_THROW(ParseRobotDescription("<robot name='x'><link name='a'>"), std::runtime_error);
  EXPECT_THROW(ParseRobotDescription("not xml at all"), std::runtime_error);
}

TEST(RobotDescription, RejectsMovingJointWithoutLimits) {
  const std::string urdf =
      "<robot name='r'><link name='a'/><link name='b'/>"
      "<joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/></joint></robot>";
  try {
    ParseRobotDescription(urdf);
    FAIL() << "accepted a revolute joint without limits";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("[j]"), std::string::npos) << e.what();  // urdfdom's reason, one line
  }
}

TEST(RobotDescription, RejectsMeshes) {
  const std::string urdf =
      "<robot name='r'><link name='a'><collision><geometry><mesh filename='x.stl'/></geometry></collision></link>"
      "</robot>";
  EXPECT_THROW(ParseRobotDescription(urdf), std::runtime_error);
}

TEST(RobotDescription, MissingFileNamesThePath) {
  try {
    LoadRobotDescription("/nonexistent/robot.urdf");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
  }
}

TEST(TiagoSetup, StartConfigurationIsPalHome) {
  const JointVector q = StartConfiguration(RightArm());
  EXPECT_DOUBLE_EQ(q[0], 0.15);
  EXPECT_DOUBLE_EQ(q[1], -1.1);
  EXPECT_DOUBLE_EQ(q[5], -1.5708);
  EXPECT_DOUBLE_EQ(q[8], 0.0);
  EXPECT_DOUBLE_EQ(q[9], 0.0);
}

// Swaps "_right" and "_left" in a link or joint name ("gripper_right_left_finger_link" names the right
// gripper's left finger: only the side after the first underscore is the arm).
std::string MirrorName(const std::string& name) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"arm_right_", "arm_left_"},
                                 {"arm_left_", "arm_right_"}, {"gripper_right_", "gripper_left_"},
                                 {"gripper_left_", "gripper_right_"}})
    if (name.rfind(from, 0) == 0) return to + name.substr(from.size());
  return name;
}

std::set<std::pair<std::string, std::string>> RulePairs(const PlanningGroup& g, bool mirror) {
  std::set<std::pair<std::string, std::string>> pairs;
  for (const SelfCollisionRule& rule : g.self_collision_rules)
    for (const std::string& a : rule.moving)
      for (const std::string& b : rule.against) pairs.insert({mirror ? MirrorName(a) : a, mirror ? MirrorName(b) : b});
  return pairs;
}

TEST(PlanningGroup, LeftMirrorsRightNameForName) {
  const RobotDescription robot = LoadRobotDescription(DefaultUrdfPath());
  const PlanningGroup& right = RightArm();
  const PlanningGroup& left = LeftArm();
  ASSERT_EQ(left.joint_names.size(), static_cast<size_t>(kDof));
  for (int i = 0; i < kDof; ++i) {
    EXPECT_EQ(left.joint_names[i], MirrorName(right.joint_names[i]));
    EXPECT_NE(robot.FindJoint(left.joint_names[i]), nullptr) << left.joint_names[i];
  }
  EXPECT_EQ(left.grasp_frame, "gripper_left_grasping_frame");
  EXPECT_EQ(left.shoulder_link, "arm_left_1_link");
  EXPECT_EQ(RulePairs(left, false), RulePairs(right, true));
  for (const auto& [a, b] : RulePairs(left, false)) {
    EXPECT_NE(robot.FindLink(a), nullptr) << a;
    EXPECT_NE(robot.FindLink(b), nullptr) << b;
  }
  EXPECT_EQ(StartConfiguration(left), StartConfiguration(right));  // PAL home: same numbers for both arms
  EXPECT_EQ(ParseArm("left"), Arm::kLeft);
  EXPECT_THROW(ParseArm("both"), std::invalid_argument);
}

}  // namespace
}  // namespace switchopt
