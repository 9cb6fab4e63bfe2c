// Importing published Fetch-gripper grasp sets as grasp sets of the TIAGo++'s PAL gripper (grasp_io.h).
//
// The one transform (facts: scenereplica.md §8.2; the gripper axes coincide, approach +x, closing ±y,
// pad width z):   T_object_grasp = T_object_wrist_roll · Trans(0.121, t_y, 0)
//   - T_object_wrist_roll: the pose of Fetch's wrist_roll_link in the object model frame, as published;
//   - 0.121 m = Fetch pad centre (wrist_roll x 0.166) − PAL pad centre (grasping frame x 0.045): the pads'
//     centres are aligned, so the contact patch sits mid-pad on the nearly twice as long PAL pads;
//   - t_y = 0, except MGG's asymmetric fingers: (dofs[1] − dofs[0]) / 2, SceneReplica's re-centring of
//     MGG Fetch poses.
// Opening: the Fetch finger gap a file gives for a grasp (w) plus 3 mm per side, capped at the PAL's
// 0.09 m; a grasp with w > 0.09 m cannot be held by the PAL gripper and is dropped (counted). A grasp with
// no finger values is approached fully open (0.09 m), as SceneReplica approaches with the gripper open.
//
// Formats (JSON; other keys are ignored):
//   scenereplica: SceneReplica's refined_grasps/fetch_gripper-<object>.json:
//     {"grasps": [{"pose": [x, y, z, qx, qy, qz, qw]  (scalar-last, ROS order), "dofs": [d0, d1] optional
//                  (Fetch finger joints, 0..0.05 m each, w = d0 + d1)}, ...]}
//   mgg: MultiGripperGrasp, one file per (object, gripper), IROS 2024 layout:
//     {"gripper": "fetch_gripper", "object_id": ..., "pose": [[x, y, z, qw, qx, qy, qz], ...]  (Isaac
//      order, scalar-first), "dofs": [[a, b], ...]  (Isaac USD joints: -0.025 open, closing toward +,
//      so each finger's gap is 0.025 - a and w = 0.05 - a - b), optional "fall_time": [s, ...] or
//      "result": [1|0, ...]}
//     Grasps labelled unsuccessful (result 0, or fall_time below 1 s, -1 = never touched) are dropped.
// Positions are metres; quaternions must be unit within 1e-3 (published floats) and are renormalized.
#pragma once

#include <string>

#include "planner/grasp/grasp.h"

namespace switchopt {

enum class FetchGraspFormat { kSceneReplica, kMgg };

// "scenereplica" or "mgg"; std::invalid_argument otherwise.
FetchGraspFormat ParseFetchGraspFormat(const std::string& name);

inline constexpr double kFetchWristToPalGraspM = 0.121;  // wrist_roll_link -> PAL grasping frame, along x
inline constexpr double kImportClearancePerSideM = 0.003;
inline constexpr double kMggMinFallTimeS = 1.0;            // MGG's results printer's default threshold

struct ImportedGrasps {
  GraspSet set;             // in the object frame: T_world_object is the identity
  int read = 0;             // grasps in the file
  int dropped_opening = 0;  // needed more than the PAL gripper's 0.09 m
  int dropped_unsuccessful = 0;  // MGG grasps labelled unsuccessful
};

// T_object_wrist_roll -> T_object_grasp of the PAL gripper (the transform above).
Pose FetchWristToPalGrasp(const Pose& T_object_wrist_roll, double lateral_shift_m = 0.0);

// Converts the text of a file in `format` for `object`. Throws InputError ("grasp file '<source>':
// <field>: <reason>", one line) for malformed input: not JSON, missing or mistyped fields, non-finite
// numbers, non-unit quaternions, lists of unequal length, a gripper other than fetch_gripper (mgg), and a
// file of which no grasp is left.
ImportedGrasps ImportFetchGrasps(const std::string& text, const std::string& source, FetchGraspFormat format,
                                 const std::string& object);

}  // namespace switchopt
