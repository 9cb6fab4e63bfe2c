// How far a convex solid (sim/convex_solid.h) reaches along one axis of a frame inside a prism around
// that axis: the grasp filter's question "where does the object touch the pads, and does anything lie
// between them". Units: metres; the solid in the world frame, the prism and the extent in the frame
// T_world_frame places in the world.
#pragma once

#include "models/robot_description.h"
#include "sim/convex_solid.h"

namespace switchopt {

// The y range (in frame `T_world_frame`) that the solid occupies inside the prism
// {x in [x0, x1], z in [z0, z1], any y} of that frame; false if it does not enter the prism. Exact for
// boxes (vertices of box ∩ prism) and half-spaces (corner lines); other solids by lines along y spaced
// <= `spacing_m` over the rectangle (error below spacing^2 / (8 radius) on curved surfaces, and below
// spacing / 2 where an edge of the solid crosses the rectangle).
bool PrismExtent(const ConvexSolid& s, const Pose& T_world_frame, double x0, double x1, double z0, double z1,
                 double spacing_m, double* y_min, double* y_max);

}  // namespace switchopt
