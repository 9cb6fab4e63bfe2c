#include "sim/primitive_distance.h"

#include <algorithm>
#include <cmath>

namespace switchopt {
namespace {

double SignOf(double v) { return v >= 0.0 ? 1.0 : -1.0; }

double BoxSignedDistance(const Eigen::Vector3d& q, const Eigen::Vector3d& half, Eigen::Vector3d* n) {
  const Eigen::Vector3d d = q.cwiseAbs() - half;
  if (d.maxCoeff() > 0.0) {  // outside: distance to the nearest face, edge or corner
    const Eigen::Vector3d e = d.cwiseMax(0.0);
    const double dist = e.norm();
    for (int k = 0; k < 3; ++k) (*n)[k] = SignOf(q[k]) * e[k] / dist;
    return dist;
  }
  int k = 0;  // inside: the nearest face
  d.maxCoeff(&k);
  *n = Eigen::Vector3d::Zero();
  (*n)[k] = SignOf(q[k]);
  return d[k];
}

double CylinderSignedDistance(const Eigen::Vector3d& q, double radius, double half_height, Eigen::Vector3d* n) {
  const double rho = std::hypot(q.x(), q.y());
  // On the axis every radial direction is nearest; any one serves.
  const Eigen::Vector3d radial = rho > 1e-12 ? Eigen::Vector3d(q.x() / rho, q.y() / rho, 0) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d axial(0, 0, SignOf(q.z()));
  const double dr = rho - radius, dz = std::abs(q.z()) - half_height;
  if (dr > 0 && dz > 0) {  // nearest to the rim
    const double dist = std::hypot(dr, dz);
    *n = (dr * radial + dz * axial) / dist;
    return dist;
  }
  const bool radial_nearest = dr > 0 || (dz <= 0 && dr > dz);
  *n = radial_nearest ? radial : axial;
  return radial_nearest ? dr : dz;
}

// The same distances without normals, in the solid's frame: what the search along the capsule's axis
// evaluates ~50 times per pair.
double LocalSignedDistance(const ConvexSolid& solid, const Eigen::Vector3d& q) {
  if (solid.type == ConvexSolid::Type::kBox) {
    const Eigen::Vector3d d = q.cwiseAbs() - solid.half;
    const double outside = d.maxCoeff();
    return outside > 0.0 ? d.cwiseMax(0.0).norm() : outside;
  }
  const double dr = std::sqrt(q.x() * q.x() + q.y() * q.y()) - solid.half.x(), dz = std::abs(q.z()) - solid.half.z();
  return dr > 0 && dz > 0 ? std::sqrt(dr * dr + dz * dz) : std::max(dr, dz);
}

}  // namespace

double PointSignedDistance(const ConvexSolid& solid, const Eigen::Vector3d& p, Eigen::Vector3d* outward_normal) {
  const Eigen::Vector3d q = solid.R.transpose() * (p - solid.center);
  Eigen::Vector3d n_local;
  const double dist = solid.type == ConvexSolid::Type::kBox
                          ? BoxSignedDistance(q, solid.half, &n_local)
                          : CylinderSignedDistance(q, solid.half.x(), solid.half.z(), &n_local);
  *outward_normal = solid.R * n_local;
  return dist;
}

double PointSignedDistance(const ConvexSolid& solid, const Eigen::Vector3d& p) {
  return LocalSignedDistance(solid, solid.R.transpose() * (p - solid.center));
}

PrimitiveContact CapsuleSolidContact(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                                     const ConvexSolid& solid) {
  const Eigen::Vector3d la = solid.R.transpose() * (a - solid.center), lb = solid.R.transpose() * (b - solid.center);
  auto f = [&](double s) { return LocalSignedDistance(solid, la + s * (lb - la)); };
  double best_s = 0.0, best = f(0.0);
  if ((b - a).squaredNorm() > 0.0) {
    if (const double f1 = f(1.0); f1 < best) best = f1, best_s = 1.0;
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);  // golden ratio - 1
    double lo = 0.0, hi = 1.0, x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
    for (int it = 0; it < 45; ++it) {  // 0.618^45 < 1e-9
      if (f1 <= f2) {
        hi = x2, x2 = x1, f2 = f1;
        x1 = hi - g * (hi - lo), f1 = f(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2;
        x2 = lo + g * (hi - lo), f2 = f(x2);
      }
    }
    const double s = 0.5 * (lo + hi);
    if (const double fs = f(s); fs < best) best = fs, best_s = s;
  }
  const Eigen::Vector3d p = a + best_s * (b - a);
  Eigen::Vector3d n;
  const double sd = PointSignedDistance(solid, p, &n);
  PrimitiveContact c;
  c.distance_m = sd - radius;
  c.point_solid = p - sd * n;
  c.point_capsule = p - radius * n;
  c.normal = -n;
  return c;
}

}  // namespace switchopt
