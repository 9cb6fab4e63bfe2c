#include "sim/primitive_distance.h"

#include <algorithm>
#include <cmath>

namespace switchopt {
namespace {

using Type = ConvexSolid::Type;

double SignOf(double v) { return v >= 0.0 ? 1.0 : -1.0; }

// Each shape's signed distance in its own frame (q local); the normal, when asked for, also local.
// The searches below call these ~50 times per segment with n null, so the normals cost nothing there.

double BoxSignedDistance(const Eigen::Vector3d& q, const Eigen::Vector3d& half, Eigen::Vector3d* n) {
  const Eigen::Vector3d d = q.cwiseAbs() - half;
  int k = 0;
  const double outside = d.maxCoeff(&k);
  if (outside > 0.0) {  // outside: distance to the nearest face, edge or corner
    const Eigen::Vector3d e = d.cwiseMax(0.0);
    const double dist = e.norm();
    if (n)
      for (int i = 0; i < 3; ++i) (*n)[i] = SignOf(q[i]) * e[i] / dist;
    return dist;
  }
  if (n) {  // inside: the nearest face
    *n = Eigen::Vector3d::Zero();
    (*n)[k] = SignOf(q[k]);
  }
  return outside;
}

// Without a normal (the segment search: ~50 calls per segment that only compare values) the lengths are
// the cheaper sqrt of a sum of squares; with one (a contact's reported distance and direction) std::hypot,
// which the optimizer's contacts have always been computed with. The two differ by at most an ulp, but an
// ulp in a contact changes the planned trajectory's last bits, so each stays where it was.
double Length(double x, double y, bool reported) { return reported ? std::hypot(x, y) : std::sqrt(x * x + y * y); }

double CylinderSignedDistance(const Eigen::Vector3d& q, double radius, double half_height, Eigen::Vector3d* n) {
  const double rho = Length(q.x(), q.y(), n != nullptr);
  const double dr = rho - radius, dz = std::abs(q.z()) - half_height;
  const bool rim = dr > 0 && dz > 0;
  const double dist = rim ? Length(dr, dz, n != nullptr) : std::max(dr, dz);
  if (n) {
    // On the axis every radial direction is nearest; any one serves.
    const Eigen::Vector3d radial = rho > 1e-12 ? Eigen::Vector3d(q.x() / rho, q.y() / rho, 0) : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d axial(0, 0, SignOf(q.z()));
    *n = rim ? Eigen::Vector3d((dr * radial + dz * axial) / dist) : dr > dz ? radial : axial;
  }
  return dist;
}

// Distance from the ball of `radius` about the origin; on the centre any direction serves as the normal.
double BallSignedDistance(const Eigen::Vector3d& v, double radius, Eigen::Vector3d* n) {
  const double len = v.norm();
  if (n) *n = len > 1e-12 ? Eigen::Vector3d(v / len) : Eigen::Vector3d::UnitX();
  return len - radius;
}

// A capsule is the ball swept along its axis: the distance from the nearest axis point.
double CapsuleSignedDistance(const Eigen::Vector3d& q, double radius, double half_length, Eigen::Vector3d* n) {
  const Eigen::Vector3d axis_point(0, 0, std::clamp(q.z(), -half_length, half_length));
  return BallSignedDistance(q - axis_point, radius, n);
}

double HalfSpaceSignedDistance(const Eigen::Vector3d& q, Eigen::Vector3d* n) {
  if (n) *n = Eigen::Vector3d::UnitZ();
  return q.z();
}

double LocalSignedDistance(const ConvexSolid& s, const Eigen::Vector3d& q, Eigen::Vector3d* n) {
  switch (s.type) {
    case Type::kBox:
      return BoxSignedDistance(q, s.half, n);
    case Type::kCylinder:
      return CylinderSignedDistance(q, s.half.x(), s.half.z(), n);
    case Type::kCapsule:
      return CapsuleSignedDistance(q, s.half.x(), s.half.z(), n);
    case Type::kSphere:
      return BallSignedDistance(q, s.half.x(), n);
    case Type::kHalfSpace:
      return HalfSpaceSignedDistance(q, n);
  }
  return std::numeric_limits<double>::quiet_NaN();  // not reached: every Type is handled above
}

// The minimum of a convex f over [0, 1] by golden-section search: one new evaluation per step (a ternary
// search needs two), 45 steps bring the bracket below 1e-9. The ends are candidates too, since the
// minimum of a monotone f sits there; the bracket's inner points are not (convexity puts the final
// midpoint at least as low up to the bracket's width). Returns early with the first value <= stop_below.
template <class F>
SegmentMinimum MinimizeConvex(const F& f, double stop_below) {
  SegmentMinimum best{f(0.0), 0.0};
  if (best.distance_m <= stop_below) return best;
  if (const double f1 = f(1.0); f1 < best.distance_m) best = {f1, 1.0};
  if (best.distance_m <= stop_below) return best;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);  // golden ratio - 1
  double lo = 0.0, hi = 1.0, x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 45; ++it) {  // 0.618^45 < 1e-9
    if (f1 <= stop_below) return {f1, x1};
    if (f2 <= stop_below) return {f2, x2};
    if (f1 <= f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - g * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + g * (hi - lo), f2 = f(x2);
    }
  }
  const double s = 0.5 * (lo + hi);
  if (const double fs = f(s); fs < best.distance_m) best = {fs, s};
  return best;
}

// Whether (f, s) is a better segment minimum than best: lower, or as low and nearer the segment's start
// (the leftmost of a flat minimum, where a golden-section search ends too).
bool Better(double f, double s, const SegmentMinimum& best) {
  return f < best.distance_m || (f == best.distance_m && s < best.s);
}

// The minimum of a box's signed distance along the local segment q(s) = a + s d, s in [0, 1], in closed
// form. The distance is convex along the segment, and
//  - where the segment stays outside it is the square root of g(s) = sum_i max(0, |q_i(s)| - h_i)^2, a
//    piecewise quadratic whose pieces end where a coordinate crosses a face plane (|q_i| = h_i): the
//    minimum is one piece's stationary point clamped into that piece;
//  - where the segment enters it is max_i (|q_i(s)| - h_i), the upper envelope of six lines (it is below
//    the distance everywhere and equal to it inside): the minimum is at an end or where two lines cross.
// About 20 distance evaluations where the golden-section search needs ~47.
SegmentMinimum BoxSegmentMinimum(const Eigen::Vector3d& a, const Eigen::Vector3d& d, const Eigen::Vector3d& h) {
  auto f = [&](double s) { return BoxSignedDistance(a + s * d, h, nullptr); };
  SegmentMinimum best{f(0.0), 0.0};
  auto consider = [&](double s) {
    s = std::clamp(s, 0.0, 1.0);
    if (const double v = f(s); Better(v, s, best)) best = {v, s};
  };
  // The pieces of g: ends at 0, 1 and every face-plane crossing inside.
  double ends[8];
  int n = 0;
  ends[n++] = 0.0;
  for (int i = 0; i < 3; ++i)
    if (d[i] != 0.0)
      for (double plane : {-h[i], h[i]})
        if (const double s = (plane - a[i]) / d[i]; s > 0.0 && s < 1.0) ends[n++] = s;
  ends[n++] = 1.0;
  for (int k = 2; k < n - 1; ++k)  // insertion sort of the (at most 6) crossings between the two ends
    for (int j = k; j > 1 && ends[j] < ends[j - 1]; --j) std::swap(ends[j], ends[j - 1]);
  bool enters = false;  // a piece inside all three slabs: the segment runs through the box there
  for (int k = 0; k + 1 < n; ++k) {
    const double s0 = ends[k], s1 = ends[k + 1], mid = 0.5 * (s0 + s1);
    double A = 0.0, B = 0.0;  // g = A s^2 + B s + C on the piece
    int outside = 0;
    for (int i = 0; i < 3; ++i) {
      const double q = a[i] + mid * d[i];
      if (std::abs(q) <= h[i]) continue;  // inside this slab on the whole piece: no term
      ++outside;
      const double sign = SignOf(q), c = sign * a[i] - h[i], e = sign * d[i];
      A += e * e;
      B += 2.0 * c * e;
    }
    enters |= outside == 0;
    consider(A > 0.0 ? std::clamp(-B / (2.0 * A), s0, s1) : s0);
  }
  consider(1.0);
  // Outside everywhere: that is the minimum (a piece's end on a face can read a rounding-level distance
  // above zero, so whether the segment enters is told by the pieces, not by the sign of the distance).
  if (!enters && best.distance_m > 0.0) return best;
  // Inside somewhere: the crossings of the lines sign * (a_i + s d_i) - h_i, two at a time.
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) {
      const double si = i < 3 ? 1.0 : -1.0, sj = j < 3 ? 1.0 : -1.0;
      const int ci = i % 3, cj = j % 3;
      const double slope = si * d[ci] - sj * d[cj];
      if (slope == 0.0) continue;
      const double s = ((sj * a[cj] - h[cj]) - (si * a[ci] - h[ci])) / slope;
      if (s > 0.0 && s < 1.0) consider(s);
    }
  return best;
}

}  // namespace

double PointSignedDistance(const ConvexSolid& solid, const Eigen::Vector3d& p, Eigen::Vector3d* outward_normal) {
  const Eigen::Vector3d q = solid.R.transpose() * (p - solid.center);
  if (!outward_normal) return LocalSignedDistance(solid, q, nullptr);
  Eigen::Vector3d n_local;
  const double dist = LocalSignedDistance(solid, q, &n_local);
  *outward_normal = solid.R * n_local;
  return dist;
}

SegmentMinimum SegmentSignedDistance(const ConvexSolid& solid, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                     double stop_below_m) {
  // The ends go into the solid's frame once; the search then moves along the local segment.
  const Eigen::Vector3d la = solid.R.transpose() * (a - solid.center), lb = solid.R.transpose() * (b - solid.center);
  auto f = [&](double s) { return LocalSignedDistance(solid, la + s * (lb - la), nullptr); };
  if (!((b - a).squaredNorm() > 0.0)) return {f(0.0), 0.0};  // a point
  if (solid.type == Type::kBox) return BoxSegmentMinimum(la, lb - la, solid.half);
  return MinimizeConvex(f, stop_below_m);
}

PrimitiveContact CapsuleSolidContact(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                                     const ConvexSolid& solid) {
  const Eigen::Vector3d p = a + SegmentSignedDistance(solid, a, b).s * (b - a);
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
