// Where a line crosses a convex solid (sim/convex_solid.h): the grasp filter's rays across the pads.
// Units: metres; the direction must be a unit vector, so t is a length along the line.
#pragma once

#include <Eigen/Core>

#include "sim/convex_solid.h"

namespace switchopt {

// The line o + t d (world frame, d unit) meets the solid for t in [*t0, *t1]; false if it misses. A line meets a
// convex set in one interval. Half-spaces may give infinite ends.
bool LineInterval(const ConvexSolid& solid, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t0,
                  double* t1);

// The same with o and d already in the solid's frame (for callers that hold them there).
bool LocalLineInterval(const ConvexSolid& solid, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t0,
                       double* t1);

}  // namespace switchopt
