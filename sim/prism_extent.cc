#include "sim/prism_extent.h"

#include <algorithm>
#include <cmath>

#include "models/pose_math.h"
#include "sim/line_interval.h"

namespace switchopt {
namespace {

// Running hull of the y intervals taken (a point is the interval [y, y]).
struct YRange {
  bool any = false;
  double* lo;
  double* hi;
  void Take(double y0, double y1) {
    *lo = any ? std::min(*lo, y0) : y0;
    *hi = any ? std::max(*hi, y1) : y1;
    any = true;
  }
  void Take(double y) { Take(y, y); }
};

// Exact y range of box ∩ prism: the extremes of a linear function over a convex polytope lie at its
// vertices, which are box vertices inside the prism, box edges crossing prism faces, and prism edges
// (lines along y) crossing box faces. Worked in the prism's frame, where the prism is axis-aligned.
bool BoxPrismExtent(const ConvexSolid& s, const Pose& T_world_frame, double x0, double x1, double z0, double z1,
                    double* y_min, double* y_max) {
  const Pose T_frame_world = Inverse(T_world_frame);
  ConvexSolid box = s;  // the same box, in the prism's frame
  box.center = Apply(T_frame_world, s.center);
  box.R = T_frame_world.rotation.toRotationMatrix() * s.R;
  const Eigen::Vector3d& c = box.center;
  const Eigen::Matrix3d& R = box.R;
  constexpr double kEps = 1e-12;
  auto inside = [&](const Eigen::Vector3d& p) {
    return p.x() >= x0 - kEps && p.x() <= x1 + kEps && p.z() >= z0 - kEps && p.z() <= z1 + kEps;
  };
  YRange y{false, y_min, y_max};
  Eigen::Vector3d v[8];
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
    v[i] = c + R * sign.cwiseProduct(s.half);
    if (inside(v[i])) y.Take(v[i].y());
  }
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (i & bit) continue;  // each edge once, from its lower-sign end
      const Eigen::Vector3d &a = v[i], &b = v[i | bit];
      for (int axis : {0, 2})
        for (double plane : {axis == 0 ? x0 : z0, axis == 0 ? x1 : z1}) {
          const double da = a[axis] - plane, db = b[axis] - plane;
          if ((da > 0) == (db > 0) || da == db) continue;
          const Eigen::Vector3d p = a + (da / (da - db)) * (b - a);
          if (inside(p)) y.Take(p.y());
        }
    }
  const Eigen::Matrix3d Rt = R.transpose();
  for (double x : {x0, x1})
    for (double z : {z0, z1}) {
      double t0, t1;
      if (LocalLineInterval(box, Rt * (Eigen::Vector3d(x, 0, z) - c), Rt.col(1), &t0, &t1)) {
        y.Take(t0);
        y.Take(t1);
      }
    }
  return y.any;
}

}  // namespace

bool PrismExtent(const ConvexSolid& s, const Pose& T_world_frame, double x0, double x1, double z0, double z1,
                 double spacing_m, double* y_min, double* y_max) {
  if (s.type == ConvexSolid::Type::kBox) return BoxPrismExtent(s, T_world_frame, x0, x1, z0, z1, y_min, y_max);
  // Half-space: the y bound along a line is affine in (x, z), so the rectangle's corner lines are exact.
  const bool corners = s.type == ConvexSolid::Type::kHalfSpace;
  const int nx = corners ? 1 : std::max(1, static_cast<int>(std::ceil((x1 - x0) / spacing_m)));
  const int nz = corners ? 1 : std::max(1, static_cast<int>(std::ceil((z1 - z0) / spacing_m)));
  const Eigen::Vector3d dir = T_world_frame.rotation.toRotationMatrix().col(1);
  YRange y{false, y_min, y_max};
  for (int i = 0; i <= nx; ++i)
    for (int k = 0; k <= nz; ++k) {
      const Eigen::Vector3d local(x0 + (x1 - x0) * i / nx, 0.0, z0 + (z1 - z0) * k / nz);
      double t0, t1;
      if (LineInterval(s, Apply(T_world_frame, local), dir, &t0, &t1)) y.Take(t0, t1);
    }
  return y.any;
}

}  // namespace switchopt
