// ConvexSolid: the convex primitives whose distances are computed exactly (sim/primitive_distance.h),
// line intervals (sim/line_interval.h) and prism extents (sim/prism_extent.h) are taken of.
//
// Conventions shared by all of them: units are metres; center, R and every point or direction passed to
// a query are in the world frame; the solid's own frame has its origin at `center` and axes the columns
// of R. A cylinder's and capsule's axis is the frame's z axis, and so is a half-space's outward normal
// (the solid is the side local z <= 0, MuJoCo's plane with its infinite extent).
#pragma once

#include <Eigen/Core>

namespace switchopt {

struct ConvexSolid {
  enum class Type { kBox, kCylinder, kCapsule, kSphere, kHalfSpace };
  Type type = Type::kBox;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // columns: the solid's axes
  // Box: half extents. Cylinder / capsule: (radius, radius, half length of the axis). Sphere: (r, r, r).
  // Half-space: unused.
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
};

// Radius of a sphere about `center` that contains the solid (infinite for a half-space): a cheap
// early-out before an exact query.
double BoundingRadius(const ConvexSolid& solid);

}  // namespace switchopt
