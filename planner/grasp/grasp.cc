#include "planner/grasp/grasp.h"

#include "models/pose_math.h"

namespace switchopt {

std::string ValidateStandoff(double standoff_m) {
  return standoff_m >= 0.0 && standoff_m <= 0.5 ? "" : "standoff_m must be in [0, 0.5]";
}

Pose StandoffPose(const Pose& T_grasp, double standoff_m) { return Compose(T_grasp, Translation(-standoff_m, 0, 0)); }

Pose GraspSet::WorldGrasp(int i) const { return Compose(T_world_object, grasps.at(i).T_object_grasp); }

Pose GraspSet::WorldStandoff(int i) const { return StandoffPose(WorldGrasp(i), standoff_m); }

}  // namespace switchopt
