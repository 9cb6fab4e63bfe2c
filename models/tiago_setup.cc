#include "models/tiago_setup.h"

namespace switchopt {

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

JointVector StartConfiguration(const PlanningGroup& group) {
  JointVector q;
  for (int i = 0; i < kDof; ++i) q[i] = StartJointPositions().at(group.joint_names[i]);
  return q;
}

JointVector OfferConfiguration(const PlanningGroup& group) {
  JointVector q = StartConfiguration(group);
  const double offer[7] = {1.47, 0.5776, 0.0601, 1.0064, -1.7003, 0, 0};
  for (int k = 0; k < 7; ++k) q[1 + k] = offer[k];
  return q;
}

}  // namespace switchopt

namespace switchopt {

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
