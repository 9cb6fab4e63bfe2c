// The convex-primitive library (sim/convex_solid.h, primitive_distance.h, line_interval.h, prism_extent.h,
// geom_solid.h) against computations that share none of its formulas: every shape's point distance against
// the nearest of dense surface samples (sign from a membership test written here), its normal against
// finite differences, segment distances against dense sampling along the segment, line intervals and
// prism extents against membership along densely sampled lines; plus hand values and capsule contacts.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "models/pose_math.h"
#include "sim/box_overlap.h"
#include "sim/geom_solid.h"
#include "sim/line_interval.h"
#include "sim/primitive_distance.h"
#include "sim/prism_extent.h"

namespace switchopt {
namespace {

using Type = ConvexSolid::Type;
constexpr double kPi = 3.14159265358979323846;

// Random cases of the tests against a dense sampled reference. CI's sanitizer pass looks for memory errors
// and undefined behaviour on the same code paths, not for statistics, and each case costs ~60x its Release
// time there (ASan + UBSan at -O1, measured): it draws a sixth of them.
#ifdef SWITCHOPT_SANITIZER_BUILD
constexpr int kDenseReferenceTrials = 10;
#else
constexpr int kDenseReferenceTrials = 60;
#endif

const Type kAllTypes[] = {Type::kBox, Type::kCylinder, Type::kCapsule, Type::kSphere, Type::kHalfSpace};

const char* Name(Type t) {
  switch (t) {
    case Type::kBox: return "box";
    case Type::kCylinder: return "cylinder";
    case Type::kCapsule: return "capsule";
    case Type::kSphere: return "sphere";
    case Type::kHalfSpace: return "half-space";
  }
  return "?";
}

ConvexSolid Box(const Eigen::Vector3d& half) {
  ConvexSolid s;
  s.half = half;
  return s;
}

ConvexSolid Round(Type type, double radius, double half_length) {
  ConvexSolid s;
  s.type = type;
  s.half = Eigen::Vector3d(radius, radius, type == Type::kSphere ? radius : half_length);
  return s;
}

// A solid of the type with random sizes (2-9 cm), centre and orientation.
ConvexSolid RandomSolid(Type type, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  ConvexSolid s = type == Type::kBox ? Box(Eigen::Vector3d(0.055, 0.055, 0.055) + 0.035 * Eigen::Vector3d(u(rng), u(rng), u(rng)))
                                     : Round(type, 0.04 + 0.02 * u(rng), 0.06 + 0.03 * u(rng));
  s.center = 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  s.R = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
  return s;
}

Eigen::Vector3d Local(const ConvexSolid& s, const Eigen::Vector3d& p) { return s.R.transpose() * (p - s.center); }

// Membership straight from each shape's definition.
bool Inside(const ConvexSolid& s, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = Local(s, p);
  const double r = s.half.x(), rho2 = q.x() * q.x() + q.y() * q.y();
  switch (s.type) {
    case Type::kBox:
      return std::abs(q.x()) <= s.half.x() && std::abs(q.y()) <= s.half.y() && std::abs(q.z()) <= s.half.z();
    case Type::kCylinder:
      return rho2 <= r * r && std::abs(q.z()) <= s.half.z();
    case Type::kCapsule: {
      const double beyond = std::max(0.0, std::abs(q.z()) - s.half.z());
      return rho2 + beyond * beyond <= r * r;
    }
    case Type::kSphere:
      return q.squaredNorm() <= r * r;
    case Type::kHalfSpace:
      return q.z() <= 0;
  }
  return false;
}

// Points of the solid's surface (world frame) spaced at most about h apart. The half-space's plane is
// sampled over the square of half side 0.4 m about its centre: the test points lie well inside it.
std::vector<Eigen::Vector3d> SurfaceSamples(const ConvexSolid& s, double h) {
  std::vector<Eigen::Vector3d> local;
  auto steps = [h](double length) { return std::max(1, static_cast<int>(std::ceil(length / h))); };
  auto grid = [&](double a_half, double b_half, auto&& put) {  // put(a, b) over [-a_half, a_half] x [-b_half, b_half]
    const int na = steps(2 * a_half), nb = steps(2 * b_half);
    for (int i = 0; i <= na; ++i)
      for (int j = 0; j <= nb; ++j) put(-a_half + 2 * a_half * i / na, -b_half + 2 * b_half * j / nb);
  };
  const double r = s.half.x(), hz = s.half.z();
  auto ring = [&](double z, double radius) {  // a circle about the axis
    const int n = steps(2 * kPi * radius);
    for (int i = 0; i < n; ++i) local.emplace_back(radius * std::cos(2 * kPi * i / n), radius * std::sin(2 * kPi * i / n), z);
  };
  auto ball_cap = [&](double z0, double sign) {  // the half sphere about (0, 0, z0) on the `sign` side
    const int n = steps(0.5 * kPi * r);
    for (int i = 0; i <= n; ++i) {
      const double polar = 0.5 * kPi * i / n;
      ring(z0 + sign * r * std::cos(polar), r * std::sin(polar));
    }
  };
  switch (s.type) {
    case Type::kBox:
      for (int k = 0; k < 3; ++k)
        for (double side : {-1.0, 1.0}) {
          const int a = (k + 1) % 3, b = (k + 2) % 3;
          grid(s.half[a], s.half[b], [&](double u, double v) {
            Eigen::Vector3d q;
            q[k] = side * s.half[k], q[a] = u, q[b] = v;
            local.push_back(q);
          });
        }
      break;
    case Type::kCylinder:
      for (int i = 0; i <= steps(2 * hz); ++i) ring(-hz + 2 * hz * i / steps(2 * hz), r);
      for (double z : {-hz, hz})
        for (int i = 0; i <= steps(r); ++i) ring(z, r * i / steps(r));
      break;
    case Type::kCapsule:
      for (int i = 0; i <= steps(2 * hz); ++i) ring(-hz + 2 * hz * i / steps(2 * hz), r);
      ball_cap(hz, 1.0);
      ball_cap(-hz, -1.0);
      break;
    case Type::kSphere:
      ball_cap(0.0, 1.0);
      ball_cap(0.0, -1.0);
      break;
    case Type::kHalfSpace:
      grid(0.4, 0.4, [&](double u, double v) { local.emplace_back(u, v, 0.0); });
      break;
  }
  std::vector<Eigen::Vector3d> world;
  for (const Eigen::Vector3d& q : local) world.push_back(s.center + s.R * q);
  return world;
}

double ReferenceSignedDistance(const ConvexSolid& s, const std::vector<Eigen::Vector3d>& surface, const Eigen::Vector3d& p) {
  double nearest = 1e9;
  for (const Eigen::Vector3d& x : surface) nearest = std::min(nearest, (p - x).norm());
  return Inside(s, p) ? -nearest : nearest;
}

// A point of the cube 1.2 times the solid's bounding sphere (0.15 m for a half-space): inside, near the
// surface and out, in proportions that exercise each.
Eigen::Vector3d RandomPointNear(const ConvexSolid& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const double reach = s.type == Type::kHalfSpace ? 0.15 : 1.2 * BoundingRadius(s);
  return s.center + reach * Eigen::Vector3d(u(rng), u(rng), u(rng));
}

TEST(PrimitiveDistanceTest, PointDistancesMatchHandValues) {
  Eigen::Vector3d n;
  const ConvexSolid box = Box({0.1, 0.2, 0.3});
  EXPECT_NEAR(PointSignedDistance(box, {0.15, 0, 0}, &n), 0.05, 1e-12);
  EXPECT_TRUE(n.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(PointSignedDistance(box, {0.13, 0.24, 0}, &n), 0.05, 1e-12);  // edge: hypot(0.03, 0.04)
  EXPECT_TRUE(n.isApprox(Eigen::Vector3d(0.6, 0.8, 0)));
  EXPECT_NEAR(PointSignedDistance(box, {0, 0, -0.28}, &n), -0.02, 1e-12);  // inside, nearest the bottom
  EXPECT_TRUE(n.isApprox(-Eigen::Vector3d::UnitZ()));

  const ConvexSolid cyl = Round(Type::kCylinder, 0.05, 0.1);
  EXPECT_NEAR(PointSignedDistance(cyl, {0, 0.08, 0}, &n), 0.03, 1e-12);
  EXPECT_TRUE(n.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(PointSignedDistance(cyl, {0.08, 0, 0.14}, &n), 0.05, 1e-12);  // rim: hypot(0.03, 0.04)
  EXPECT_TRUE(n.isApprox(Eigen::Vector3d(0.6, 0, 0.8)));
  EXPECT_NEAR(PointSignedDistance(cyl, {0.04, 0, 0}, &n), -0.01, 1e-12);
  EXPECT_NEAR(PointSignedDistance(cyl, {0, 0, 0.095}, &n), -0.005, 1e-12);
  EXPECT_TRUE(n.isApprox(Eigen::Vector3d::UnitZ()));

  const ConvexSolid capsule = Round(Type::kCapsule, 0.05, 0.1);
  EXPECT_NEAR(PointSignedDistance(capsule, {0.03, 0, 0.14}, &n), 0.0, 1e-12);  // on the end ball
  EXPECT_NEAR(PointSignedDistance(capsule, {0, 0.09, 0.05}, &n), 0.04, 1e-12);
  EXPECT_TRUE(n.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(PointSignedDistance(capsule, {0, 0, -0.2}, &n), 0.05, 1e-12);
  EXPECT_TRUE(n.isApprox(-Eigen::Vector3d::UnitZ()));

  ConvexSolid sphere = Round(Type::kSphere, 0.05, 0);
  sphere.center = Eigen::Vector3d(1, 0, 0);
  EXPECT_NEAR(PointSignedDistance(sphere, {1, 0.03, 0.04}, &n), 0.0, 1e-12);
  EXPECT_NEAR(PointSignedDistance(sphere, {1.01, 0, 0}, &n), -0.04, 1e-12);
  EXPECT_TRUE(n.isApprox(Eigen::Vector3d::UnitX()));

  ConvexSolid floor;
  floor.type = Type::kHalfSpace;
  floor.center = Eigen::Vector3d(0, 0, 0.7);
  EXPECT_NEAR(PointSignedDistance(floor, {3, -2, 0.75}, &n), 0.05, 1e-12);
  EXPECT_TRUE(n.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(PointSignedDistance(floor, {0, 0, 0.6}), -0.1, 1e-12);
}

// Every shape, random poses, points inside and out: the distance is that of the nearest surface sample
// (2 mm apart: within 1.5 mm), with the sign of membership; with and without the normal it is the same.
TEST(PrimitiveDistanceTest, PointDistancesMatchSurfaceSampling) {
  std::mt19937 rng(11);
  for (Type type : kAllTypes) {
    int inside = 0;
    for (int trial = 0; trial < 6; ++trial) {
      const ConvexSolid s = RandomSolid(type, rng);
      const std::vector<Eigen::Vector3d> surface = SurfaceSamples(s, 0.002);
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d p = RandomPointNear(s, rng);
        Eigen::Vector3d n;
        const double d = PointSignedDistance(s, p, &n);
        EXPECT_NEAR(d, ReferenceSignedDistance(s, surface, p), 1.5e-3) << Name(type) << " trial " << trial;
        EXPECT_NEAR(d, PointSignedDistance(s, p), 1e-15) << Name(type);  // the cylinder's may differ by an ulp
        inside += d < 0;
      }
    }
    EXPECT_GT(inside, 0) << Name(type) << ": no point inside, the sign went untested";
  }
}

// The normal is the distance's gradient: central differences along each axis reproduce it (points a few
// millimetres from edges and axes aside, where the distance has a kink).
TEST(PrimitiveDistanceTest, NormalsAreTheDistanceGradient) {
  std::mt19937 rng(5);
  const double h = 1e-6;
  for (Type type : kAllTypes) {
    int checked = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const ConvexSolid s = RandomSolid(type, rng);
      const Eigen::Vector3d p = RandomPointNear(s, rng);
      Eigen::Vector3d n, gradient;
      PointSignedDistance(s, p, &n);
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(k);
        gradient[k] = (PointSignedDistance(s, p + e) - PointSignedDistance(s, p - e)) / (2 * h);
      }
      // Away from kinks a 1 mm step either way along the normal changes the distance by exactly 1 mm.
      if (std::abs(PointSignedDistance(s, p + 1e-3 * n) - PointSignedDistance(s, p - 1e-3 * n) - 2e-3) > 1e-9 ||
          !(std::abs(gradient.norm() - 1.0) < 1e-6))
        continue;
      EXPECT_NEAR((gradient - n).norm(), 0.0, 1e-5) << Name(type) << " trial " << trial;
      ++checked;
    }
    EXPECT_GT(checked, 100) << Name(type);
  }
}

// Segments of every shape: the distance equals the minimum over 20001 segment points (5e-6 m apart along
// a 0.1 m segment), the reported point has that distance, and a stop threshold above the minimum returns
// a value no larger than the threshold.
TEST(PrimitiveDistanceTest, SegmentDistancesMatchDenseSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (Type type : kAllTypes) {
    for (int trial = 0; trial < kDenseReferenceTrials; ++trial) {
      const ConvexSolid s = RandomSolid(type, rng);
      const Eigen::Vector3d a = s.center + 0.15 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      const Eigen::Vector3d b = a + 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      double reference = 1e9;
      for (int k = 0; k <= 20000; ++k) reference = std::min(reference, PointSignedDistance(s, a + k / 20000.0 * (b - a)));
      const SegmentMinimum m = SegmentSignedDistance(s, a, b);
      EXPECT_NEAR(m.distance_m, reference, 5e-6) << Name(type) << " trial " << trial;
      EXPECT_LE(m.distance_m, reference + 1e-12) << Name(type) << " trial " << trial;
      EXPECT_NEAR(m.distance_m, PointSignedDistance(s, a + m.s * (b - a)), 1e-12) << Name(type);
      const SegmentMinimum early = SegmentSignedDistance(s, a, b, reference + 0.01);
      EXPECT_LE(early.distance_m, reference + 0.01) << Name(type) << " trial " << trial;
      EXPECT_NEAR(early.distance_m, PointSignedDistance(s, a + early.s * (b - a)), 1e-12) << Name(type);
    }
  }
  const ConvexSolid box = Box({0.1, 0.1, 0.1});
  const SegmentMinimum point = SegmentSignedDistance(box, {0.3, 0, 0}, {0.3, 0, 0});  // a == b
  EXPECT_NEAR(point.distance_m, 0.2, 1e-12);
}

// The interval of random lines through every shape against membership sampled every 0.1 mm along the line:
// the sampled inside stretch lies within [t0, t1] and reaches within 0.1 mm of both ends; lines that no
// sample finds inside miss (or cross a sliver thinner than 0.2 mm).
TEST(PrimitiveDistanceTest, LineIntervalsMatchSampledMembership) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const double step = 1e-4, reach = 0.4;
  for (Type type : kAllTypes) {
    int hits = 0, misses = 0;
    for (int trial = 0; trial < 150; ++trial) {
      const ConvexSolid s = RandomSolid(type, rng);
      const Eigen::Vector3d o = RandomPointNear(s, rng);
      const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      double lo = 1e9, hi = -1e9;
      for (double t = -reach; t <= reach; t += step)
        if (Inside(s, o + t * d)) lo = std::min(lo, t), hi = std::max(hi, t);
      double t0, t1;
      const bool hit = LineInterval(s, o, d, &t0, &t1);
      if (lo > hi) {
        EXPECT_TRUE(!hit || std::min(t1, reach) - std::max(t0, -reach) < 2 * step) << Name(type) << " trial " << trial;
        ++misses;
        continue;
      }
      ASSERT_TRUE(hit) << Name(type) << " trial " << trial;
      // A half-space's interval is unbounded on one side; the samples stop at +-reach.
      EXPECT_NEAR(std::max(t0, -reach), lo, step) << Name(type) << " trial " << trial;
      EXPECT_NEAR(std::min(t1, reach), hi, step) << Name(type) << " trial " << trial;
      ++hits;
    }
    EXPECT_GT(hits, 20) << Name(type);
    if (type != Type::kHalfSpace) {
      EXPECT_GT(misses, 10) << Name(type);
    }
  }
}

// The y extent inside a prism of a random frame: membership sampled along y every 0.2 mm on lines 1 mm
// apart over the rectangle. The round shapes' PrismExtent takes the same lines, so it agrees to the step;
// the box's is exact, so it contains the sampled extent and exceeds it by no more than the lines miss.
TEST(PrimitiveDistanceTest, PrismExtentsMatchSampledMembership) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  const double x0 = -0.01, x1 = 0.015, z0 = -0.02, z1 = 0.005, grid = 1e-3, step = 2e-4;
  for (Type type : {Type::kBox, Type::kCylinder, Type::kCapsule, Type::kSphere}) {
    int entered = 0;
    for (int trial = 0; trial < 12; ++trial) {
      const ConvexSolid s = RandomSolid(type, rng);
      const Pose T = MakePose(s.center + 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng)),
                              Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()));
      double lo = 1e9, hi = -1e9;
      for (double x = x0; x <= x1 + 1e-12; x += grid)
        for (double z = z0; z <= z1 + 1e-12; z += grid)
          for (double y = -0.25; y <= 0.25; y += step)
            if (Inside(s, Apply(T, Eigen::Vector3d(x, y, z)))) lo = std::min(lo, y), hi = std::max(hi, y);
      double y_min, y_max;
      const bool in = PrismExtent(s, T, x0, x1, z0, z1, grid, &y_min, &y_max);
      if (lo > hi) {
        EXPECT_FALSE(in && y_max - y_min > 2e-3) << Name(type) << " trial " << trial;
        continue;
      }
      ASSERT_TRUE(in) << Name(type) << " trial " << trial;
      const double tolerance = type == Type::kBox ? 3e-3 : 1.5 * step;
      EXPECT_NEAR(y_min, lo, tolerance) << Name(type) << " trial " << trial;
      EXPECT_NEAR(y_max, hi, tolerance) << Name(type) << " trial " << trial;
      EXPECT_LE(y_min, lo + step) << Name(type) << " trial " << trial;
      EXPECT_GE(y_max, hi - step) << Name(type) << " trial " << trial;
      ++entered;
    }
    EXPECT_GT(entered, 4) << Name(type);
  }
}

// The closed-form box minimum where a search would be least sure: an axis right through a 4 cm table top
// (both ends outside, where MuJoCo 2.2.2 can read a separation: query_pairs_test) is deepest at the top's
// middle plane; an axis parallel to the top has a flat minimum, reported at its start; one that passes an
// edge diagonally meets it at the point a dense sampling finds.
TEST(PrimitiveDistanceTest, BoxSegmentMinimumThroughAlongAndPastATop) {
  ConvexSolid top = Box({0.4, 0.4, 0.02});
  top.center = {0.7, 0.0, 0.73};
  const SegmentMinimum through = SegmentSignedDistance(top, {0.8, 0.1, 0.78}, {0.8, 0.1, 0.68});
  EXPECT_NEAR(through.distance_m, -0.02, 1e-12);
  EXPECT_NEAR(through.s, 0.5, 1e-12);
  const SegmentMinimum tilted = SegmentSignedDistance(top, {0.8, 0.1, 0.78}, {0.9, 0.1, 0.68});  // in at x = 0.83
  EXPECT_NEAR(tilted.distance_m, -0.02, 1e-12);
  const SegmentMinimum along = SegmentSignedDistance(top, {0.5, 0.0, 0.76}, {0.9, 0.0, 0.76});
  EXPECT_NEAR(along.distance_m, 0.01, 1e-12);
  EXPECT_EQ(along.s, 0.0);
  const Eigen::Vector3d a(1.15, -0.1, 0.80), b(1.05, 0.1, 0.74);  // past the x = 1.1 edge of the top face
  double reference = 1e9;
  for (int k = 0; k <= 20000; ++k) reference = std::min(reference, PointSignedDistance(top, a + k / 20000.0 * (b - a)));
  const SegmentMinimum past = SegmentSignedDistance(top, a, b);
  EXPECT_LE(past.distance_m, reference + 1e-12);
  EXPECT_NEAR(past.distance_m, reference, 1e-7);
  EXPECT_NEAR(past.distance_m, PointSignedDistance(top, a + past.s * (b - a)), 1e-12);
}

// A 5 mm finger pushed into a table top: MuJoCo 2.2.2 reads -0.005 at every depth; the exact depth grows.
TEST(PrimitiveDistanceTest, DeepCapsuleInBoxReportsItsDepth) {
  const ConvexSolid top = Box({0.4, 0.4, 0.02});
  for (double depth : {0.002, 0.01, 0.018}) {  // less than the top's thickness: deeper, the bottom face is nearer
    const Eigen::Vector3d a(0, 0, 0.02 - depth), b(0, 0, 0.12 - depth);
    const PrimitiveContact c = CapsuleSolidContact(a, b, 0.005, top);
    EXPECT_NEAR(c.distance_m, -depth - 0.005, 1e-9) << depth;
    EXPECT_TRUE(c.normal.isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
  }
}

// Random capsules against every shape: the distance equals the minimum over 20001 axis points, the witness
// on the solid lies on its surface, and the witnesses are `distance` apart along the normal.
TEST(PrimitiveDistanceTest, RandomCapsuleContactsMatchDenseSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (Type type : kAllTypes)
    for (int trial = 0; trial < kDenseReferenceTrials; ++trial) {
      const ConvexSolid s = RandomSolid(type, rng);
      const Eigen::Vector3d a = s.center + 0.2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      const Eigen::Vector3d b = a + 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      const double r = 0.01 + 0.01 * u(rng);
      const PrimitiveContact c = CapsuleSolidContact(a, b, r, s);
      double reference = 1e9;
      for (int k = 0; k <= 20000; ++k) reference = std::min(reference, PointSignedDistance(s, a + k / 20000.0 * (b - a)));
      EXPECT_NEAR(c.distance_m, reference - r, 5e-6) << Name(type) << " trial " << trial;
      EXPECT_LE(c.distance_m, reference - r + 1e-12) << Name(type) << " trial " << trial;
      EXPECT_NEAR(PointSignedDistance(s, c.point_solid), 0.0, 1e-9) << Name(type) << " trial " << trial;
      EXPECT_NEAR(c.normal.norm(), 1.0, 1e-12);
      EXPECT_NEAR(c.normal.dot(c.point_solid - c.point_capsule), c.distance_m, 1e-9) << Name(type) << " trial " << trial;
    }
}

// Box penetration depth (the scene check's, where MuJoCo 2.2.2's box-box depth is wrong): a flat sugar box
// at yaw 126 deg resting on a table top touches it (depth 0, MuJoCo said 642 mm), sunk 5 mm it is 5 mm deep,
// a box tilted 30 deg whose lowest corner is 3 mm below the top is 3 mm deep, boxes apart are not, and the
// depth is symmetric.
TEST(PrimitiveDistanceTest, BoxPenetrationDepthIsTheSmallestSeparatingTranslation) {
  ConvexSolid table = Box({0.4, 0.6, 0.02});
  table.center = {0.7, 0.0, 0.73};  // top at 0.75
  ConvexSolid sugar = Box({0.088, 0.046, 0.0225});
  sugar.R = Eigen::AngleAxisd(126.368 * kPi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  sugar.center = {0.675, 0.0857, 0.7725};
  EXPECT_NEAR(BoxPenetrationDepth(table, sugar), 0.0, 1e-12);
  sugar.center.z() -= 0.005;
  EXPECT_NEAR(BoxPenetrationDepth(table, sugar), 0.005, 1e-12);
  EXPECT_NEAR(BoxPenetrationDepth(sugar, table), 0.005, 1e-12);

  ConvexSolid tilted = Box({0.05, 0.03, 0.02});
  tilted.R = Eigen::AngleAxisd(30.0 * kPi / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const double below_centre = 0.03 * std::sin(30.0 * kPi / 180.0) + 0.02 * std::cos(30.0 * kPi / 180.0);
  tilted.center = {0.7, 0.1, 0.75 + below_centre - 0.003};
  EXPECT_NEAR(BoxPenetrationDepth(table, tilted), 0.003, 1e-12);

  tilted.center.z() += 0.01;
  EXPECT_LT(BoxPenetrationDepth(table, tilted), 0.0);
  ConvexSolid sphere;
  sphere.type = ConvexSolid::Type::kSphere;
  EXPECT_THROW(BoxPenetrationDepth(table, sphere), std::invalid_argument);
}

TEST(PrimitiveDistanceTest, SphereIsACapsuleWithoutLength) {
  const PrimitiveContact c = CapsuleSolidContact({0, 0, 0.2}, {0, 0, 0.2}, 0.03, Round(Type::kCylinder, 0.05, 0.1));
  EXPECT_NEAR(c.distance_m, 0.07, 1e-12);
  EXPECT_TRUE(c.point_capsule.isApprox(Eigen::Vector3d(0, 0, 0.17)));
  EXPECT_TRUE(c.point_solid.isApprox(Eigen::Vector3d(0, 0, 0.1)));
}

TEST(PrimitiveDistanceTest, BoundingRadiusContainsTheSolid) {
  std::mt19937 rng(13);
  for (Type type : {Type::kBox, Type::kCylinder, Type::kCapsule, Type::kSphere}) {
    const ConvexSolid s = RandomSolid(type, rng);
    double farthest = 0;
    for (const Eigen::Vector3d& x : SurfaceSamples(s, 0.002)) farthest = std::max(farthest, (x - s.center).norm());
    EXPECT_GE(BoundingRadius(s), farthest - 1e-12) << Name(type);
    EXPECT_NEAR(BoundingRadius(s), farthest, 1e-3) << Name(type) << ": a loose bound";
  }
  ConvexSolid plane;
  plane.type = Type::kHalfSpace;
  EXPECT_TRUE(std::isinf(BoundingRadius(plane)));
}

// Geoms as solids: MuJoCo's sizes become half extents / (radius, radius, half length); types without an
// exact distance are refused by name.
TEST(PrimitiveDistanceTest, GeomSolidReadsMujocoSizesAndRefusesOtherTypes) {
  const std::string xml =
      "<mujoco><worldbody><geom name='floor' type='plane' size='1 1 0.1'/>"
      "<geom name='b' type='box' size='0.1 0.2 0.3' pos='1 2 3'/>"
      "<geom name='c' type='cylinder' size='0.05 0.4'/><geom name='k' type='capsule' size='0.02 0.3'/>"
      "<geom name='s' type='sphere' size='0.07'/><geom name='e' type='ellipsoid' size='0.1 0.2 0.3'/>"
      "</worldbody></mujoco>";
  const std::string path = ::testing::TempDir() + "/geom_solid_test.xml";
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs(xml.c_str(), f);
  std::fclose(f);
  char error[500] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  EXPECT_EQ(GeomSolid(m, d, 0).type, Type::kHalfSpace);
  const ConvexSolid box = GeomSolid(m, d, 1);
  EXPECT_EQ(box.type, Type::kBox);
  EXPECT_TRUE(box.half.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_TRUE(box.center.isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_EQ(GeomSolid(m, d, 2).type, Type::kCylinder);
  EXPECT_TRUE(GeomSolid(m, d, 2).half.isApprox(Eigen::Vector3d(0.05, 0.05, 0.4)));
  EXPECT_EQ(GeomSolid(m, d, 3).type, Type::kCapsule);
  EXPECT_TRUE(GeomSolid(m, d, 3).half.isApprox(Eigen::Vector3d(0.02, 0.02, 0.3)));
  EXPECT_EQ(GeomSolid(m, d, 4).type, Type::kSphere);
  EXPECT_TRUE(GeomSolid(m, d, 4).half.isApprox(Eigen::Vector3d::Constant(0.07)));
  try {
    GeomSolid(m, d, 5);
    ADD_FAILURE() << "an ellipsoid became a solid";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'e'"), std::string::npos) << e.what();
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace switchopt
