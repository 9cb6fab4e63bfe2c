#include "models/tiago_setup.h"

namespace switchopt {

const std::vector<std::string>& PlanningJointNames() {
  static const std::vector<std::string> names = {
      "torso_lift_joint",  "arm_right_1_joint", "arm_right_2_joint", "arm_right_3_joint",
      "arm_right_4_joint", "arm_right_5_joint", "arm_right_6_joint", "arm_right_7_joint",
      "gripper_right_right_finger_joint", "gripper_right_left_finger_joint"};
  return names;
}

const std::map<std::string, double>& StartJointPositions() {
  // PAL play_motion `home`, final point (facts tiago_dual.md §9): the same numbers for both arms.
  static const std::map<std::string, double> start = [] {
    const double home[7] = {-1.1, 1.4679, 2.714, 1.7095, -1.5708, 1.37, 0.0};
    std::map<std::string, double> m;
    m["torso_lift_joint"] = 0.15;
    for (const char* side : {"right", "left"}) {
      for (int k = 0; k < 7; ++k)
        m[std::string("arm_") + side + "_" + std::to_string(k + 1) + "_joint"] = home[k];
      m[std::string("gripper_") + side + "_right_finger_joint"] = 0.0;
      m[std::string("gripper_") + side + "_left_finger_joint"] = 0.0;
    }
    m["head_1_joint"] = 0.0;
    m["head_2_joint"] = -1.031;
    return m;
  }();
  return start;
}

JointVector StartConfiguration() {
  JointVector q;
  const auto& names = PlanningJointNames();
  for (int i = 0; i < kDof; ++i) q[i] = StartJointPositions().at(names[i]);
  return q;
}

JointVector OfferConfiguration() {
  JointVector q = StartConfiguration();
  const double offer[7] = {1.47, 0.5776, 0.0601, 1.0064, -1.7003, 0, 0};
  for (int k = 0; k < 7; ++k) q[1 + k] = offer[k];
  return q;
}

}  // namespace switchopt

namespace switchopt {

const std::vector<SelfCollisionRule>& SelfCollisionRules() {
  static const std::vector<SelfCollisionRule> rules = [] {
    const std::vector<std::string> right_distal = {
        "arm_right_3_link", "arm_right_4_link", "arm_right_5_link", "arm_right_6_link", "arm_right_tool_link",
        "gripper_right_link", "gripper_right_right_finger_link", "gripper_right_left_finger_link"};
    std::vector<std::string> body = {"base_link", "torso_fixed_link", "torso_fixed_column_link",
                                     "torso_lift_link", "head_1_link", "head_2_link", "gripper_left_link",
                                     "arm_left_tool_link", "gripper_left_right_finger_link",
                                     "gripper_left_left_finger_link"};
    for (int k = 1; k <= 6; ++k) body.push_back("arm_left_" + std::to_string(k) + "_link");
    // arm_3 and arm_4 are too close along the chain to reach the shoulder links 1-2.
    const std::vector<std::string> wrist = {"arm_right_5_link", "arm_right_6_link", "arm_right_tool_link",
                                            "gripper_right_link", "gripper_right_right_finger_link",
                                            "gripper_right_left_finger_link"};
    return std::vector<SelfCollisionRule>{{right_distal, body}, {wrist, {"arm_right_1_link", "arm_right_2_link"}}};
  }();
  return rules;
}

const std::vector<std::string>& GripperLinks() {
  static const std::vector<std::string> links = {"gripper_right_link", "gripper_right_right_finger_link",
                                                 "gripper_right_left_finger_link"};
  return links;
}

ServoGains ServoGainsFor(const std::string& joint_name) {
  // Stiffness from the published MuJoCo Menagerie TIAGo++ actuators; damping from the PAL URDF (ROS 2).
  if (joint_name == "torso_lift_joint") return {50000.0, 1000.0, 1.0};
  if (joint_name.rfind("head_", 0) == 0) return {20.0, 0.5, 0.01};
  if (joint_name.find("finger") != std::string::npos) return {500.0, 80.0, 0.1};
  static const double kp[7] = {250, 1500, 600, 1000, 80, 80, 80};
  static const double damping[7] = {40, 40, 40, 40, 1, 1, 1};
  for (int k = 0; k < 7; ++k) {
    const std::string suffix = "_" + std::to_string(k + 1) + "_joint";
    if (joint_name.size() > suffix.size() && joint_name.rfind("arm_", 0) == 0 &&
        joint_name.compare(joint_name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return {kp[k], damping[k], 0.1};
  }
  return {};
}

}  // namespace switchopt
