// A trial's grasp candidates from a grasp-set file (--grasp-file) instead of the generator.
//
// The file's candidates are poses in the object frame (T_object_grasp, planner/grasp/grasp_io.h); they are placed
// at the object's resting pose in the trial's scene, so one file serves every scene holding that object.
// The file's own T_world_object (where it was written) and standoff_m are not used: the standoff is the
// trial's (--standoff-m), like a generated set's. At most `max_count` (--grasps K) candidates are kept, the
// first K in file order.
#pragma once

#include <string>

#include "planner/grasp/grasp.h"
#include "sim/world.h"

namespace switchopt {

// Throws InputError (one line naming the file and the field) for a malformed file (ReadGraspSet), a file
// whose "object" is not `object`, or one without grasps; std::invalid_argument when the scene has no
// `object`. Openings outside [0, 0.09] m are refused by ReadGraspSet.
GraspSet LoadTrialGraspFile(const World& world, const std::string& path, const std::string& object, double standoff_m,
                            int max_count);

}  // namespace switchopt
