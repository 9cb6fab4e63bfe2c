// Exact signed distances between a capsule (or sphere) and a box or cylinder, for the pairs where MuJoCo
// 2.2.2's own answer is wrong:
//  - capsule-box: once the capsule's axis enters the box, mj_collision reports -radius whatever the depth
//    (measured: an axis 2 mm or 40 mm deep both read -0.005 for a 5 mm finger), so the optimizer cannot see
//    progress while it pulls a finger out of the table;
//  - capsule/sphere-cylinder: routed through libccd (MPR), which under-estimates separated distances by up
//    to ~2.5 mm at the planner's 2.5 cm query distance (shared facts, toolchain.md §3) - as large as the
//    2 mm grasp clearance itself.
// Signed distance: > 0 separated, < 0 penetrating, in metres. For penetration it is the depth of the
// capsule's deepest axis point below the solid's surface, minus the radius (a smooth, monotone measure the
// optimizer can descend; equal to the true penetration depth when the axis is nearly parallel to a face).
// All coordinates in the world frame.
#pragma once

#include <Eigen/Core>

namespace switchopt {

struct ConvexSolid {
  enum class Type { kBox, kCylinder };
  Type type = Type::kBox;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // columns: the solid's axes (cylinder axis = column 2)
  Eigen::Vector3d half = Eigen::Vector3d::Zero();   // box half extents; cylinder (radius, radius, half height)
};

// Signed distance from p to the solid's surface (negative inside) and the outward unit normal of the
// nearest surface point (the direction in which the distance grows fastest).
double PointSignedDistance(const ConvexSolid& solid, const Eigen::Vector3d& p, Eigen::Vector3d* outward_normal);
// The same distance without the normal (cheaper).
double PointSignedDistance(const ConvexSolid& solid, const Eigen::Vector3d& p);

struct PrimitiveContact {
  double distance_m = 0;
  Eigen::Vector3d point_capsule = Eigen::Vector3d::Zero();  // witness on the capsule's surface
  Eigen::Vector3d point_solid = Eigen::Vector3d::Zero();    // witness on the solid's surface
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();        // unit, from the capsule toward the solid
};

// The capsule with axis [a, b] and radius r (a == b: a sphere) against the solid. The signed distance of
// a convex solid is convex along a segment, so a golden-section search over the axis finds its minimum
// (to ~1e-9 of the axis length).
PrimitiveContact CapsuleSolidContact(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                                     const ConvexSolid& solid);

}  // namespace switchopt
