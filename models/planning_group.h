// PlanningGroup: which arm a trial plans with, as a value (not a compile-time constant).
//
// Each TIAGo++ arm gives a 10-DOF group, in this order: torso_lift_joint (m), arm_<side>_1..7_joint (rad),
// then the two finger joints of that side's gripper (m, each finger's travel; gap = sum). Everything
// else (the other arm and gripper, the head) is held at the start configuration. The two grippers are
// identical, so a grasp pose of `gripper_<side>_grasping_frame` (x approach, y closing axis, z pad width)
// means the same thing for either arm.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace switchopt {

enum class Arm { kRight, kLeft };

const char* ArmName(Arm arm);  // "right" / "left"
// "right" or "left"; throws std::invalid_argument naming the accepted values otherwise.
Arm ParseArm(const std::string& name);

// Self-collision: every link of `moving` against every link of `against`. Pairs not listed are never
// checked (adjacent links, links rigidly attached to each other, pairs that cannot touch).
struct SelfCollisionRule {
  std::vector<std::string> moving;
  std::vector<std::string> against;
};

struct PlanningGroup {
  Arm arm = Arm::kRight;
  std::vector<std::string> joint_names;     // kDof names, in planning-vector order (see above)
  std::string grasp_frame;                  // gripper_<side>_grasping_frame: what costs and grasps refer to
  std::string shoulder_link;                // arm_<side>_1_link: where the arm's reach is measured from
  std::vector<std::string> gripper_links;   // palm and fingers: the grasp margins apply to these
  std::array<std::string, 2> finger_links;  // gripper_<side>_right_finger_link, ..._left_finger_link
  // The moving arm's distal links and gripper against the body, the head and the other (static) arm,
  // and its wrist and gripper against its own shoulder links. The other arm's rules are left out: it
  // does not move, so its pairs could only ever report the start configuration's constant distances.
  std::vector<SelfCollisionRule> self_collision_rules;
};

// The group of one arm (built once; the left one mirrors the right one name for name).
const PlanningGroup& PlanningGroupFor(Arm arm);
inline const PlanningGroup& RightArm() { return PlanningGroupFor(Arm::kRight); }
inline const PlanningGroup& LeftArm() { return PlanningGroupFor(Arm::kLeft); }

}  // namespace switchopt
