// Grasp candidates and grasp sets for the PAL gripper of the TIAGo++ (either arm: the grippers are identical).
//
// Grasp frame = the planning group's gripper_<side>_grasping_frame: x = approach direction (out of the palm, along
// the fingers), y = finger closing axis (the right finger moves along -y, the left along +y), z = pad width.
// The finger pads run from x = -0.010 to +0.100 (centre +0.045); the palm face is at x = -0.022.
// Units: metres, radians. Poses are T_parent_child (see models/pose_math.h).
#pragma once

#include <string>
#include <vector>

#include "models/robot_description.h"

namespace switchopt {

struct GraspCandidate {
  int index = 0;          // stable id within its grasp set (generated sets: 0..n-1 in farthest-point order)
  Pose T_object_grasp;    // grasp frame in the object (body) frame
  double opening_m = 0;   // total finger gap at the grasp (each finger travels opening_m / 2), in [0, 0.09]
};

// The standoff distance, m, when none is given: SceneReplica's and GTO's 0.10 m. The one default of the
// project: a trial's value is TrialOptions::standoff_m (--standoff-m); the grasp generator checks the closed
// gripper at it and every GraspSet records the value its standoff poses use.
inline constexpr double kDefaultStandoffM = 0.10;
// "" if standoff_m is a usable standoff distance ([0, 0.5] m), else a one-line reason.
std::string ValidateStandoff(double standoff_m);

// The standoff (pre-grasp) pose: T_grasp · Trans(-standoff_m, 0, 0), i.e. backed off along the approach axis
// with the grasp's orientation (paper §II-A).
Pose StandoffPose(const Pose& T_grasp, double standoff_m);

// The grasps of one object, with the object pose they were generated for.
struct GraspSet {
  std::string object;     // YCB id = scene body name
  Pose T_world_object;    // object body frame in the world (base_footprint) frame
  std::vector<GraspCandidate> grasps;
  double standoff_m = kDefaultStandoffM;  // what WorldStandoff backs off by
  // The file the set was read from (name without folder, content hash); "" for a generated set.
  std::string source_file, source_hash;

  Pose WorldGrasp(int i) const;     // T_world_grasp of grasps[i]
  Pose WorldStandoff(int i) const;  // T_world_standoff of grasps[i]
};

}  // namespace switchopt
