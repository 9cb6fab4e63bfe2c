#include "sim/line_interval.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace switchopt {
namespace {

using Type = ConvexSolid::Type;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Each clip narrows [t0, t1] to where the line is inside one more convex piece; a line parallel to the
// piece's boundary is inside everywhere or nowhere.

// Line against |q_k| <= h for the local coordinate q_k = o + t d.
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

// Line (d unit) against the ball of radius r about c: sets [t0, t1] outright.
bool BallInterval(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c, double r,
                  double* t0, double* t1) {
  const Eigen::Vector3d oc = o - c;
  const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - r * r);
  if (disc < 0) return false;
  *t0 = -b - std::sqrt(disc);
  *t1 = -b + std::sqrt(disc);
  return true;
}

bool CylinderInterval(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& half, double* t0,
                      double* t1) {
  return ClipRadial(o, d, half.x(), t0, t1) && ClipSlab(o.z(), d.z(), half.z(), t0, t1);
}

// A capsule is covered by its cylinder and its two end balls: the line's interval is the hull of its
// intervals with these pieces.
bool CapsuleInterval(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& half, double* t0,
                     double* t1) {
  bool any = false;
  double lo = kInf, hi = -kInf, a, b;
  auto merge = [&](bool hit) {
    if (!hit) return;
    any = true;
    lo = std::min(lo, a);
    hi = std::max(hi, b);
  };
  a = -kInf, b = kInf;
  merge(CylinderInterval(o, d, half, &a, &b));
  merge(BallInterval(o, d, Eigen::Vector3d(0, 0, -half.z()), half.x(), &a, &b));
  merge(BallInterval(o, d, Eigen::Vector3d(0, 0, half.z()), half.x(), &a, &b));
  *t0 = lo;
  *t1 = hi;
  return any;
}

bool HalfSpaceInterval(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t0, double* t1) {
  if (std::abs(d.z()) < 1e-15) return o.z() <= 0;
  (d.z() > 0 ? *t1 : *t0) = -o.z() / d.z();
  return true;
}

}  // namespace

bool LocalLineInterval(const ConvexSolid& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t0,
                       double* t1) {
  *t0 = -kInf;
  *t1 = kInf;
  switch (s.type) {
    case Type::kBox:
      for (int k = 0; k < 3; ++k)
        if (!ClipSlab(o[k], d[k], s.half[k], t0, t1)) return false;
      return true;
    case Type::kCylinder:
      return CylinderInterval(o, d, s.half, t0, t1);
    case Type::kSphere:
      return BallInterval(o, d, Eigen::Vector3d::Zero(), s.half.x(), t0, t1);
    case Type::kCapsule:
      return CapsuleInterval(o, d, s.half, t0, t1);
    case Type::kHalfSpace:
      return HalfSpaceInterval(o, d, t0, t1);
  }
  return false;
}

bool LineInterval(const ConvexSolid& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t0, double* t1) {
  return LocalLineInterval(s, s.R.transpose() * (o - s.center), s.R.transpose() * d, t0, t1);
}

}  // namespace switchopt
