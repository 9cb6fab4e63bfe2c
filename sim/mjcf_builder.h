// Compiles a RobotDescription into MJCF text that includes a scene file.
//
// Every URDF link becomes a body (with a site of the same name at its origin, so any link is a frame),
// fixed joints become welded child bodies, revolute/prismatic joints become hinge/slide joints with the
// URDF range, and every moving joint gets a position actuator (gains from tiago_setup). The robot's
// root is placed at the world origin: world frame == base_footprint.
//
// Collision filtering: robot geoms get contype=1/conaffinity=2, so no robot-robot contacts come from
// the bitmasks; the self-collision pairs that can touch are explicit <pair> elements (the planning
// group's SelfCollisionRules).
// Environment geoms are set up after compilation by World.
#pragma once

#include <string>

#include <vector>

#include "models/planning_group.h"
#include "models/robot_description.h"

namespace switchopt {

// `scene_file_name` is the name under which World puts the scene MJCF into MuJoCo's virtual file system.
std::string BuildRobotSceneMjcf(const RobotDescription& robot, const std::string& scene_file_name,
                               const std::vector<SelfCollisionRule>& self_collision_rules);

// MJCF of only the links from the robot's root to `tip_link` (each with its site), with their joints and
// origins exactly as in BuildRobotSceneMjcf, and no geoms, actuators or scene: a kinematics-only model of
// one frame's chain (see sim/chain_kinematics.h). Throws std::invalid_argument for an unknown link.
std::string BuildFrameChainMjcf(const RobotDescription& robot, const std::string& tip_link);

}  // namespace switchopt
