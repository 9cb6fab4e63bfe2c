// Exact capsule-box/cylinder signed distances: hand-computed values, a dense-sampling reference on random
// poses, and witness points / normals consistent with the distance.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "sim/primitive_distance.h"

namespace switchopt {
namespace {

ConvexSolid Box(const Eigen::Vector3d& half) {
  ConvexSolid s;
  s.half = half;
  return s;
}

ConvexSolid Cylinder(double radius, double half_height) {
  ConvexSolid s;
  s.type = ConvexSolid::Type::kCylinder;
  s.half = Eigen::Vector3d(radius, radius, half_height);
  return s;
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

  const ConvexSolid cyl = Cylinder(0.05, 0.1);
  EXPECT_NEAR(PointSignedDistance(cyl, {0, 0.08, 0}, &n), 0.03, 1e-12);
  EXPECT_TRUE(n.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(PointSignedDistance(cyl, {0.08, 0, 0.14}, &n), 0.05, 1e-12);  // rim: hypot(0.03, 0.04)
  EXPECT_TRUE(n.isApprox(Eigen::Vector3d(0.6, 0, 0.8)));
  EXPECT_NEAR(PointSignedDistance(cyl, {0.04, 0, 0}, &n), -0.01, 1e-12);
  EXPECT_NEAR(PointSignedDistance(cyl, {0, 0, 0.095}, &n), -0.005, 1e-12);
  EXPECT_TRUE(n.isApprox(Eigen::Vector3d::UnitZ()));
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

// Random capsules against random boxes and cylinders: the distance equals the minimum over 20001 axis
// points, the witness on the solid lies on its surface, and the witnesses are `distance` apart along the
// normal.
TEST(PrimitiveDistanceTest, RandomPairsMatchDenseSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    ConvexSolid s = trial % 2 ? Cylinder(0.05 + 0.04 * u(rng), 0.1 + 0.05 * u(rng))
                              : Box(Eigen::Vector3d(0.1, 0.06, 0.08) + 0.04 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
    s.center = 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    s.R = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    const Eigen::Vector3d a = 0.2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d b = a + 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const double r = 0.01 + 0.01 * u(rng);
    const PrimitiveContact c = CapsuleSolidContact(a, b, r, s);
    double reference = 1e9;
    Eigen::Vector3d n;
    for (int k = 0; k <= 20000; ++k) reference = std::min(reference, PointSignedDistance(s, a + k / 20000.0 * (b - a), &n));
    EXPECT_NEAR(c.distance_m, reference - r, 5e-6) << trial;  // the sampling step is 5e-6 m
    EXPECT_LE(c.distance_m, reference - r + 1e-12) << trial;
    EXPECT_NEAR(PointSignedDistance(s, c.point_solid, &n), 0.0, 1e-9) << trial;
    EXPECT_NEAR(c.normal.norm(), 1.0, 1e-12);
    EXPECT_NEAR(c.normal.dot(c.point_solid - c.point_capsule), c.distance_m, 1e-9) << trial;
  }
}

TEST(PrimitiveDistanceTest, SphereIsACapsuleWithoutLength) {
  const PrimitiveContact c = CapsuleSolidContact({0, 0, 0.2}, {0, 0, 0.2}, 0.03, Cylinder(0.05, 0.1));
  EXPECT_NEAR(c.distance_m, 0.07, 1e-12);
  EXPECT_TRUE(c.point_capsule.isApprox(Eigen::Vector3d(0, 0, 0.17)));
  EXPECT_TRUE(c.point_solid.isApprox(Eigen::Vector3d(0, 0, 0.1)));
}

}  // namespace
}  // namespace switchopt
