// The TIAGo++ set-up every trial shares: the size of a planning group (models/planning_group.h), the
// fixed start configuration and the servo gains.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "models/planning_group.h"

namespace switchopt {

constexpr int kDof = 10;          // size of a planning group (either arm)
constexpr int kArmDof = 8;        // torso + 7 arm joints: what IK solves for
constexpr int kTorsoIndex = 0;    // torso_lift_joint in the planning vector (vertical, m)
constexpr int kFingerIndex0 = 8;  // first finger joint in the planning vector
using JointVector = Eigen::Matrix<double, kDof, 1>;

// Start configuration of every joint of the robot, by name (PAL `home` for both arms, torso 0.15, fingers
// closed, head tilted down at the table: head_2 = -1.031 puts the camera axis through (0.45, 0, 0.75)).
const std::map<std::string, double>& StartJointPositions();
// The start configuration restricted to a planning group. PAL uses the same joint values for both arms,
// so the two groups' start vectors are equal (the left arm's pose is the y-mirror of the right's).
JointVector StartConfiguration(const PlanningGroup& group);
// PAL play_motion `offer` (torso 0.15, arm extended forward at about 0.88 m), fingers closed: a reference
// pose with the gripper over the table front (tests, benchmarks).
JointVector OfferConfiguration(const PlanningGroup& group);

}  // namespace switchopt

namespace switchopt {

// Position-servo and joint-damping settings for execution in MuJoCo physics.
struct ServoGains {
  double kp = 0.0;        // N m/rad or N/m
  double damping = 0.0;   // joint damping, N m s/rad or N s/m
  double armature = 0.0;  // kg m^2 (rotor inertia; also keeps explicit integration stable)
};
ServoGains ServoGainsFor(const std::string& joint_name);

}  // namespace switchopt
