// Exact penetration depth of two boxes, for the scene checks: MuJoCo 2.2.2's box-box collision reports
// depths that are wrong for rotated boxes (a sugar box lying on the table top at yaw 126 deg, touching it,
// came out 642 mm deep).
// Units: metres; both solids in one frame (world).
#pragma once

#include "sim/convex_solid.h"

namespace switchopt {

// Separating-axis test of two boxes (ConvexSolid::Type::kBox, half extents in `half`) over the 15 candidate
// axes (3 face normals each, 9 edge-edge cross products). Returns the smallest overlap along them: for
// interpenetrating boxes (> 0) it is the penetration depth, the shortest translation that separates them
// (for convex polyhedra that translation lies along one of these axes); <= 0 when they touch or are apart
// (then it is not their distance). Precondition: both solids are boxes (std::invalid_argument otherwise).
double BoxPenetrationDepth(const ConvexSolid& a, const ConvexSolid& b);

}  // namespace switchopt
