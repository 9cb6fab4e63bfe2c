// Extra decorations drawn into a rendered scene (trajectories, targets), in the WORLD frame.
// They are real 3-D geoms, so they are depth-tested against the scene (hidden behind objects).
#pragma once

#include <array>
#include <variant>
#include <vector>

namespace switchopt::render {

using Vec3 = std::array<double, 3>;   // world frame, m
using Rgba = std::array<float, 4>;    // components in [0, 1]

// A polyline through points_m (world frame, m), drawn as GL lines of width_px pixels
// (screen-space width: constant regardless of distance). Uses points_m.size()-1 scene geoms.
struct LineStrip {
  std::vector<Vec3> points_m;
  Rgba rgba = {1.0f, 1.0f, 0.0f, 1.0f};
  double width_px = 2.0;
};

// A lit sphere of radius_m centred at pos_m (world frame). Uses one scene geom.
struct SphereMarker {
  Vec3 pos_m = {0, 0, 0};
  double radius_m = 0.02;
  Rgba rgba = {0.0f, 1.0f, 0.0f, 1.0f};
};

using Overlay = std::variant<LineStrip, SphereMarker>;

}  // namespace switchopt::render
