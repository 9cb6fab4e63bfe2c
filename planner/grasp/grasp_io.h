// Grasp-set files (JSON, nlohmann-json).
//
// Format (version 1; metres, unit quaternions in w, x, y, z order):
//   {
//     "format": "switchopt-grasp-set", "version": 1,
//     "object": "035_power_drill",
//     "frames": { ...human-readable conventions, ignored on reading... },
//     "T_world_object": {"position": [x, y, z], "quaternion_wxyz": [w, x, y, z]},
//     "standoff_m": 0.1,
//     "grasps": [ {"index": 0, "opening_m": 0.058,
//                  "T_object_grasp": {"position": [...], "quaternion_wxyz": [...]},
//                  "T_world_grasp":  {"position": [...], "quaternion_wxyz": [...]}}, ... ]
//   }
// world = base_footprint; object = the object's body frame; grasp = gripper_<side>_grasping_frame (x approach, y closing
// axis, z pad width). T_object_grasp is authoritative; T_world_grasp (= T_world_object · T_object_grasp)
// is written for other tools and checked on reading. On reading, "T_world_object", every "T_world_grasp",
// "index" (default: the grasp's position in the list), "standoff_m" (default 0.1) and "frames" may be left
// out, so that a hand-written or imported file needs only the object and T_object_grasp + opening_m.
#pragma once

#include <string>

#include "planner/grasp/grasp.h"

namespace switchopt {

// Throws std::runtime_error if the file cannot be written.
void WriteGraspSet(const std::string& path, const GraspSet& set);
// The JSON text WriteGraspSet writes (one line).
std::string GraspSetToJson(const GraspSet& set);

// Throws std::runtime_error with a one-line message naming the file and the offending field for unreadable
// or malformed files: invalid JSON, a missing field or one of the wrong type, a non-finite number, a
// quaternion whose norm is off 1 by more than 1e-6, an opening outside [0, 0.09], a duplicate index, or a
// T_world_grasp that disagrees with T_world_object · T_object_grasp (1e-6 m / 1e-6 rad).
GraspSet ReadGraspSet(const std::string& path);
GraspSet GraspSetFromJson(const std::string& text, const std::string& source_name);

}  // namespace switchopt
