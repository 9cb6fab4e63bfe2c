#include "models/planning_group.h"

#include <stdexcept>

namespace switchopt {
namespace {

std::string Side(Arm arm) { return ArmName(arm); }
Arm Other(Arm arm) { return arm == Arm::kRight ? Arm::kLeft : Arm::kRight; }

std::vector<std::string> ArmLinks(Arm arm, int first, int last) {
  std::vector<std::string> links;
  for (int k = first; k <= last; ++k) links.push_back("arm_" + Side(arm) + "_" + std::to_string(k) + "_link");
  return links;
}

std::vector<std::string> GripperLinksOf(Arm arm) {
  const std::string g = "gripper_" + Side(arm);
  return {g + "_link", g + "_right_finger_link", g + "_left_finger_link"};
}

std::vector<std::string> Concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<SelfCollisionRule> SelfRules(Arm arm) {
  const std::string tool = "arm_" + Side(arm) + "_tool_link";
  const std::vector<std::string> distal = Concat(Concat(ArmLinks(arm, 3, 6), {tool}), GripperLinksOf(arm));
  std::vector<std::string> body = {"base_link", "torso_fixed_link", "torso_fixed_column_link", "torso_lift_link",
                                   "head_1_link", "head_2_link"};
  body = Concat(Concat(Concat(body, GripperLinksOf(Other(arm))), {"arm_" + Side(Other(arm)) + "_tool_link"}),
                ArmLinks(Other(arm), 1, 6));
  // arm_3 and arm_4 are too close along the chain to reach the shoulder links 1-2.
  const std::vector<std::string> wrist = Concat(Concat(ArmLinks(arm, 5, 6), {tool}), GripperLinksOf(arm));
  return {{distal, body}, {wrist, ArmLinks(arm, 1, 2)}};
}

PlanningGroup MakeGroup(Arm arm) {
  PlanningGroup g;
  g.arm = arm;
  const std::string s = Side(arm);
  g.joint_names = {"torso_lift_joint"};
  for (int k = 1; k <= 7; ++k) g.joint_names.push_back("arm_" + s + "_" + std::to_string(k) + "_joint");
  g.joint_names.push_back("gripper_" + s + "_right_finger_joint");
  g.joint_names.push_back("gripper_" + s + "_left_finger_joint");
  g.grasp_frame = "gripper_" + s + "_grasping_frame";
  g.shoulder_link = "arm_" + s + "_1_link";
  g.gripper_links = GripperLinksOf(arm);
  g.finger_links = {g.gripper_links[1], g.gripper_links[2]};
  g.self_collision_rules = SelfRules(arm);
  return g;
}

}  // namespace

const char* ArmName(Arm arm) { return arm == Arm::kRight ? "right" : "left"; }

Arm ParseArm(const std::string& name) {
  if (name == "right") return Arm::kRight;
  if (name == "left") return Arm::kLeft;
  throw std::invalid_argument("unknown arm '" + name + "' (known: right, left)");
}

const PlanningGroup& PlanningGroupFor(Arm arm) {
  static const PlanningGroup right = MakeGroup(Arm::kRight);
  static const PlanningGroup left = MakeGroup(Arm::kLeft);
  return arm == Arm::kRight ? right : left;
}

}  // namespace switchopt
