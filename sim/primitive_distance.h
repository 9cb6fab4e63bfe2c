// Exact signed distances to the convex solids of sim/convex_solid.h: from a point, from a segment, and
// between a capsule (or sphere) and a solid. Units: metres; all points, normals and witnesses in the world
// frame. Signed distance: > 0 separated, < 0 penetrating.
//
// Why not MuJoCo 2.2.2's: it has no distance API, and where its margin contacts stand in for one they are
// wrong for the pairs the planner cares about:
//  - capsule-box: once the capsule's axis enters the box, mj_collision reports -radius whatever the depth
//    (measured: an axis 2 mm or 40 mm deep both read -0.005 for a 5 mm finger), so the optimizer cannot see
//    progress while it pulls a finger out of the table; with the axis right through a thin box (a finger
//    through the 4 cm table top) it can even read a separation (query_pairs_test counts these); separated,
//    it is exact but ~5x the cost of the closed form here;
//  - capsule/sphere-cylinder: routed through libccd (MPR), which under-estimates separated distances by up
//    to ~2.5 mm at the planner's 2.5 cm query distance (shared facts, toolchain.md §3) - as large as the
//    2 mm grasp clearance itself, and the grasp filter needs answers within a few millimetres of contact.
// For a penetrating capsule the distance is the depth of its deepest axis point below the solid's surface,
// minus the radius (a smooth, monotone measure the optimizer can descend; equal to the true penetration
// depth when the axis is nearly parallel to a face).
#pragma once

#include <Eigen/Core>
#include <limits>

#include "sim/convex_solid.h"

namespace switchopt {

// Signed distance from p to the solid's surface (negative inside) and, if outward_normal is not null, the
// outward unit normal of the nearest surface point (the direction in which the distance grows fastest).
// A cylinder's distance with the normal may differ from the one without by an ulp (primitive_distance.cc
// says why).
double PointSignedDistance(const ConvexSolid& solid, const Eigen::Vector3d& p,
                           Eigen::Vector3d* outward_normal = nullptr);

struct SegmentMinimum {
  double distance_m = 0;  // the smallest signed distance of a segment point
  double s = 0;           // where: the point a + s (b - a), s in [0, 1]
};

// The segment [a, b] against the solid. The signed distance to a convex solid is convex along a segment.
// For a box the minimum is found in closed form (primitive_distance.cc says how: the capsule-box pairs
// are most of the planner's collision queries); for the other solids a golden-section search finds it
// (s to ~1e-9), stopping as soon as it has seen a distance <= stop_below_m and returning that one: callers
// that only ask "closer than d?" pass d. A flat minimum is reported at its point nearest a.
SegmentMinimum SegmentSignedDistance(const ConvexSolid& solid, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                     double stop_below_m = -std::numeric_limits<double>::infinity());

struct PrimitiveContact {
  double distance_m = 0;
  Eigen::Vector3d point_capsule = Eigen::Vector3d::Zero();  // witness on the capsule's surface
  Eigen::Vector3d point_solid = Eigen::Vector3d::Zero();    // witness on the solid's surface
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();        // unit, from the capsule toward the solid
};

// The capsule with axis [a, b] and radius r (a == b: a sphere) against the solid: the segment distance of
// its axis minus r, with witnesses and normal at the axis point found.
PrimitiveContact CapsuleSolidContact(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                                     const ConvexSolid& solid);

}  // namespace switchopt
