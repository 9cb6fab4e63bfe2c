#include "planner/grasp/scene_solids.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "models/pose_math.h"

namespace switchopt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Line o + t d against |q_k| <= h_k for the local coordinate q_k = o_k + t d_k.
bool ClipSlab(double o, double d, double h, double* t0, double* t1) {
  if (std::abs(d) < 1e-15) return std::abs(o) <= h;
  double a = (-h - o) / d, b = (h - o) / d;
  if (a > b) std::swap(a, b);
  *t0 = std::max(*t0, a);
  *t1 = std::min(*t1, b);
  return *t0 <= *t1;
}

// Line against the infinite solid cylinder x^2 + y^2 <= r^2 (local coordinates).
bool ClipRadial(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double* t0, double* t1) {
  const double a = d.x() * d.x() + d.y() * d.y();
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  if (a < 1e-15) return c <= 0;
  const double b = o.x() * d.x() + o.y() * d.y();
  const double disc = b * b - a * c;
  if (disc < 0) return false;
  const double s = std::sqrt(disc);
  *t0 = std::max(*t0, (-b - s) / a);
  *t1 = std::min(*t1, (-b + s) / a);
  return *t0 <= *t1;
}

bool SphereInterval(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c, double r,
                    double* t0, double* t1) {
  const Eigen::Vector3d oc = o - c;
  const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - r * r);
  if (disc < 0) return false;
  *t0 = -b - std::sqrt(disc);
  *t1 = -b + std::sqrt(disc);
  return true;
}

Solid FromGeom(const mjModel* m, const mjData* d, int g) {
  Solid s;
  s.geom = g;
  s.body = m->geom_bodyid[g];
  s.center = Eigen::Vector3d(d->geom_xpos + 3 * g);
  s.R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * g);
  const double* size = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      s.type = SolidType::kBox;
      s.half = Eigen::Vector3d(size[0], size[1], size[2]);
      break;
    case mjGEOM_CYLINDER:
    case mjGEOM_CAPSULE:
      s.type = m->geom_type[g] == mjGEOM_CYLINDER ? SolidType::kCylinder : SolidType::kCapsule;
      s.half = Eigen::Vector3d(size[0], size[0], size[1]);
      break;
    case mjGEOM_SPHERE:
      s.type = SolidType::kSphere;
      s.half = Eigen::Vector3d::Constant(size[0]);
      break;
    case mjGEOM_PLANE:
      s.type = SolidType::kHalfSpace;
      return s;  // unbounded
    default: {
      throw std::runtime_error("grasp generation supports box, cylinder, capsule, sphere and plane scene geoms; geom '" +
                               GeomName(m, g) + "' is another type");
    }
  }
  s.bound_radius = s.type == SolidType::kCapsule ? s.half.x() + s.half.z()
                 : s.type == SolidType::kCylinder ? std::hypot(s.half.x(), s.half.z())
                                                  : s.half.norm();
  if (s.type == SolidType::kSphere) s.bound_radius = s.half.x();
  return s;
}

// Exact y range of box ∩ prism: the extremes of a linear function over a convex polytope lie at its
// vertices, which are box vertices inside the prism, box edges crossing prism faces, and prism edges
// (lines along y) crossing box faces.
bool BoxPrismExtent(const Solid& s, const Pose& T_world_frame, double x0, double x1, double z0, double z1,
                    double* y_min, double* y_max) {
  const Pose T_frame_world = Inverse(T_world_frame);
  const Eigen::Vector3d c = Apply(T_frame_world, s.center);
  const Eigen::Matrix3d R = T_frame_world.rotation.toRotationMatrix() * s.R;
  constexpr double kEps = 1e-12;
  auto inside = [&](const Eigen::Vector3d& p) {
    return p.x() >= x0 - kEps && p.x() <= x1 + kEps && p.z() >= z0 - kEps && p.z() <= z1 + kEps;
  };
  bool any = false;
  auto take = [&](const Eigen::Vector3d& p) {
    *y_min = any ? std::min(*y_min, p.y()) : p.y();
    *y_max = any ? std::max(*y_max, p.y()) : p.y();
    any = true;
  };
  Eigen::Vector3d v[8];
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
    v[i] = c + R * sign.cwiseProduct(s.half);
    if (inside(v[i])) take(v[i]);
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
          if (inside(p)) take(p);
        }
    }
  const Eigen::Matrix3d Rt = R.transpose();
  for (double x : {x0, x1})
    for (double z : {z0, z1}) {
      const Eigen::Vector3d o = Rt * (Eigen::Vector3d(x, 0, z) - c), d = Rt.col(1);
      double t0 = -kInf, t1 = kInf;
      bool hit = true;
      for (int k = 0; k < 3 && hit; ++k) hit = ClipSlab(o[k], d[k], s.half[k], &t0, &t1);
      if (hit) {
        take(Eigen::Vector3d(x, t0, z));
        take(Eigen::Vector3d(x, t1, z));
      }
    }
  return any;
}

}  // namespace

double Solid::Distance(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d local = R.transpose() * (p - center);
  switch (type) {
    case SolidType::kBox:
      return (local.cwiseAbs() - half).cwiseMax(0.0).norm();
    case SolidType::kCylinder: {
      const double dr = std::max(0.0, std::hypot(local.x(), local.y()) - half.x());
      const double dz = std::max(0.0, std::abs(local.z()) - half.z());
      return std::hypot(dr, dz);
    }
    case SolidType::kCapsule:
      return std::max(0.0, PointSegmentDistance(local, Eigen::Vector3d(0, 0, -half.z()), Eigen::Vector3d(0, 0, half.z())) -
                               half.x());
    case SolidType::kSphere:
      return std::max(0.0, local.norm() - half.x());
    case SolidType::kHalfSpace:
      return std::max(0.0, local.z());
  }
  return kInf;
}

bool Solid::LineInterval(const Eigen::Vector3d& o_world, const Eigen::Vector3d& d_world, double* t0, double* t1) const {
  const Eigen::Vector3d o = R.transpose() * (o_world - center), d = R.transpose() * d_world;
  *t0 = -kInf;
  *t1 = kInf;
  switch (type) {
    case SolidType::kBox:
      for (int k = 0; k < 3; ++k)
        if (!ClipSlab(o[k], d[k], half[k], t0, t1)) return false;
      return true;
    case SolidType::kCylinder:
      return ClipRadial(o, d, half.x(), t0, t1) && ClipSlab(o.z(), d.z(), half.z(), t0, t1);
    case SolidType::kSphere:
      return SphereInterval(o, d, Eigen::Vector3d::Zero(), half.x(), t0, t1);
    case SolidType::kCapsule: {
      // A line meets a convex set in one interval: the hull of its meetings with the covering pieces.
      bool any = false;
      double lo = kInf, hi = -kInf, a, b;
      auto merge = [&](bool hit) {
        if (!hit) return;
        any = true;
        lo = std::min(lo, a);
        hi = std::max(hi, b);
      };
      a = -kInf, b = kInf;
      merge(ClipRadial(o, d, half.x(), &a, &b) && ClipSlab(o.z(), d.z(), half.z(), &a, &b));
      merge(SphereInterval(o, d, Eigen::Vector3d(0, 0, -half.z()), half.x(), &a, &b));
      merge(SphereInterval(o, d, Eigen::Vector3d(0, 0, half.z()), half.x(), &a, &b));
      *t0 = lo;
      *t1 = hi;
      return any;
    }
    case SolidType::kHalfSpace:  // solid where local z <= 0
      if (std::abs(d.z()) < 1e-15) return o.z() <= 0;
      (d.z() > 0 ? *t1 : *t0) = -o.z() / d.z();
      return true;
  }
  return false;
}

std::vector<Solid> SceneSolids(const World& world) {
  const mjModel* m = world.model();
  MjDataPtr d = world.NewData();
  mj_kinematics(m, d.get());
  std::vector<Solid> out;
  for (int g = 0; g < m->ngeom; ++g)
    if (!world.IsRobotGeom(g)) out.push_back(FromGeom(m, d.get(), g));
  return out;
}

double SegmentDistance(const Solid& s, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double stop_below) {
  auto f = [&](double t) { return s.Distance(a + t * (b - a)); };
  double lo = 0.0, hi = 1.0;
  double best = std::min(f(0.0), f(1.0));
  for (int i = 0; i < 60 && best > stop_below; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    const double f1 = f(m1), f2 = f(m2);
    best = std::min({best, f1, f2});
    if (f1 < f2) hi = m2; else lo = m1;
    if (hi - lo < 1e-12) break;
  }
  return best;
}

bool PrismExtent(const Solid& s, const Pose& T_world_frame, double x0, double x1, double z0, double z1,
                 double spacing_m, double* y_min, double* y_max) {
  if (s.type == SolidType::kBox) return BoxPrismExtent(s, T_world_frame, x0, x1, z0, z1, y_min, y_max);
  // Half-space: the y bound along a line is affine in (x, z), so the rectangle's corner lines are exact.
  const bool corners = s.type == SolidType::kHalfSpace;
  const int nx = corners ? 1 : std::max(1, static_cast<int>(std::ceil((x1 - x0) / spacing_m)));
  const int nz = corners ? 1 : std::max(1, static_cast<int>(std::ceil((z1 - z0) / spacing_m)));
  const Eigen::Matrix3d R = T_world_frame.rotation.toRotationMatrix();
  const Eigen::Vector3d dir = R.col(1);
  bool any = false;
  for (int i = 0; i <= nx; ++i)
    for (int k = 0; k <= nz; ++k) {
      const Eigen::Vector3d local(x0 + (x1 - x0) * i / nx, 0.0, z0 + (z1 - z0) * k / nz);
      double t0, t1;
      if (!s.LineInterval(Apply(T_world_frame, local), dir, &t0, &t1)) continue;
      *y_min = any ? std::min(*y_min, t0) : t0;
      *y_max = any ? std::max(*y_max, t1) : t1;
      any = true;
    }
  return any;
}

}  // namespace switchopt
