// SceneSolids: the scene's static collision primitives (table, objects) as convex solids in the world frame,
// at the scene's resting poses, with the exact geometric queries the grasp generator needs.
//
// Chosen over a MuJoCo model of a free-floating gripper because MuJoCo 2.2.2 has no distance API and its
// margin distances for cylinders (libccd MPR) under-estimate by millimetres, while grasp filtering needs
// exact answers within a few millimetres of contact (shared facts: toolchain.md §3). Supported: box, cylinder, capsule, sphere, plane (a half-space, solid below).
// Units: metres; all coordinates in the world frame unless stated.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "models/robot_description.h"
#include "sim/world.h"

namespace switchopt {

enum class SolidType { kBox, kCylinder, kCapsule, kSphere, kHalfSpace };

struct Solid {
  SolidType type = SolidType::kBox;
  int geom = -1, body = -1;  // MuJoCo ids
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // axes; cylinder/capsule axis and half-space normal = col(2)
  // Box: half extents. Cylinder / capsule: (radius, radius, half length of the axis). Sphere: (r, r, r).
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  double bound_radius = std::numeric_limits<double>::infinity();  // bounding sphere about center

  // Euclidean distance from p to the solid (0 inside).
  double Distance(const Eigen::Vector3d& p) const;
  // The line o + t d (d unit) meets the solid for t in [*t0, *t1]; false if it misses. Half-spaces may
  // give infinite ends.
  bool LineInterval(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t0, double* t1) const;
};

// Every non-robot geom of the world at the scene's resting poses. Throws std::runtime_error naming the geom
// for unsupported types (mesh, ellipsoid, height field).
std::vector<Solid> SceneSolids(const World& world);

// Smallest distance between the segment [a, b] and the solid (0 if they meet). Exact up to ~1e-9 m: the
// distance to a convex set is convex along a segment, so a ternary search finds its minimum. Returns early
// with a value <= stop_below as soon as one is found (pass -1 to always get the minimum).
double SegmentDistance(const Solid& s, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double stop_below = -1.0);

// The y range (in frame `T_world_frame`) that the solid occupies inside the prism
// {x in [x0, x1], z in [z0, z1], any y} of that frame; false if it does not enter the prism. Exact for
// boxes (vertices of box ∩ prism) and half-spaces (corner lines); other solids by lines along y spaced
// <= `spacing_m` over the rectangle (error below spacing^2 / (8 radius) on curved surfaces, and below
// spacing / 2 where an edge of the solid crosses the rectangle).
bool PrismExtent(const Solid& s, const Pose& T_world_frame, double x0, double x1, double z0, double z1,
                 double spacing_m, double* y_min, double* y_max);

}  // namespace switchopt
