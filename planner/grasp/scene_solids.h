// SceneSolids: the scene's static collision primitives (table, objects) as the convex solids of
// sim/convex_solid.h at the scene's resting poses, with the ids the grasp generator needs to tell the
// target's parts from obstacles. Their exact queries (distance, line interval, prism extent) are those of
// sim/primitive_distance.h, sim/line_interval.h and sim/prism_extent.h.
//
// Chosen over a MuJoCo model of a free-floating gripper because MuJoCo 2.2.2 has no distance API and its
// margin distances for cylinders (libccd MPR) under-estimate by millimetres, while grasp filtering needs
// exact answers within a few millimetres of contact (shared facts: toolchain.md §3).
// Units: metres; world frame.
#pragma once

#include <limits>
#include <vector>

#include "sim/convex_solid.h"
#include "sim/world.h"

namespace switchopt {

struct SceneSolid : ConvexSolid {
  int geom = -1, body = -1;  // MuJoCo ids
  double bound_radius = std::numeric_limits<double>::infinity();  // BoundingRadius(), computed once
};

// Every non-robot geom of the world at the scene's resting poses. Throws std::runtime_error naming the geom
// for unsupported types (mesh, ellipsoid, height field).
std::vector<SceneSolid> SceneSolids(const World& world);

}  // namespace switchopt
