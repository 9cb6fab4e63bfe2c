// The TIAGo++ set-up every trial shares: the planning group and the fixed start configuration.
//
// Planning group (10 DOF, in this order): torso_lift_joint (m), arm_right_1..7_joint (rad), then the two
// right finger joints (m, each finger's travel; gap = sum). Everything else (left arm, head, left gripper)
// is held at the start configuration.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace switchopt {

constexpr int kDof = 10;          // size of the planning group
constexpr int kArmDof = 8;        // torso + 7 arm joints: what IK solves for
constexpr int kFingerIndex0 = 8;  // first finger joint in the planning vector
using JointVector = Eigen::Matrix<double, kDof, 1>;

const std::vector<std::string>& PlanningJointNames();

// The grasping frame whose pose the costs and grasps refer to.
inline const char* kGraspFrame = "gripper_right_grasping_frame";

// Start configuration of every joint of the robot, by name (PAL `home` for both arms, torso 0.15, fingers
// closed, head tilted down at the table: head_2 = -1.031 puts the camera axis through (0.45, 0, 0.75)).
const std::map<std::string, double>& StartJointPositions();
// The start configuration restricted to the planning group.
JointVector StartConfiguration();
// PAL play_motion `offer` (torso 0.15, arm extended forward at about 0.88 m), fingers closed: a reference
// pose with the gripper over the table front (tests, benchmarks).
JointVector OfferConfiguration();

}  // namespace switchopt

namespace switchopt {

// Self-collision: every link of `moving` against every link of `against`. Pairs not listed are never
// checked (adjacent links, links rigidly attached to each other, pairs that cannot touch).
struct SelfCollisionRule {
  std::vector<std::string> moving;
  std::vector<std::string> against;
};
const std::vector<SelfCollisionRule>& SelfCollisionRules();

// Links of the right gripper (palm and fingers): against the target object they get the small
// grasp margin, since closing on the object is the point.
const std::vector<std::string>& GripperLinks();

// Position-servo and joint-damping settings for execution in MuJoCo physics.
struct ServoGains {
  double kp = 0.0;        // N m/rad or N/m
  double damping = 0.0;   // joint damping, N m s/rad or N s/m
  double armature = 0.0;  // kg m^2 (rotor inertia; also keeps explicit integration stable)
};
ServoGains ServoGainsFor(const std::string& joint_name);

}  // namespace switchopt
