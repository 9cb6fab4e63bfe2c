// A MuJoCo geom as the convex solid of sim/convex_solid.h, at the pose a mjData holds (world frame,
// metres), so that its distances can be taken exactly rather than from MuJoCo 2.2.2's narrowphase.
#pragma once

#include <mujoco/mujoco.h>

#include "sim/convex_solid.h"

namespace switchopt {

// Geom g of m at the configuration of d (after mj_kinematics). Box, cylinder, capsule, sphere and plane
// (a half-space); throws std::runtime_error naming the geom for any other type (mesh, ellipsoid, height
// field), which has no exact distance here.
ConvexSolid GeomSolid(const mjModel* m, const mjData* d, int g);

}  // namespace switchopt
