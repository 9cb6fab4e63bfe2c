// The convexified subproblem's Ceres cost function (planner/trajopt/linearized_residuals.h): residuals against
// their definitions, and the Jacobians Ceres is given against central finite differences, on both sides
// of the hinges' kinks.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "planner/trajopt/linearized_residuals.h"

namespace switchopt {
namespace {

using RowVector = Eigen::Matrix<double, 1, kDof>;

JointVector RandomJoints(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  JointVector q;
  for (int k = 0; k < kDof; ++k) q[k] = u(rng);
  return q;
}

// Residuals and analytic Jacobians of `f` at the parameter blocks `x`, and central differences of every
// residual in every coordinate; expects them to agree to `tol`.
void ExpectJacobiansMatchFiniteDifferences(const ceres::CostFunction& f, std::vector<JointVector> x, double tol) {
  const int m = f.num_residuals();
  const size_t blocks = x.size();
  ASSERT_EQ(f.parameter_block_sizes().size(), blocks);
  std::vector<const double*> params;
  for (const JointVector& q : x) params.push_back(q.data());
  std::vector<std::vector<double>> jac(blocks, std::vector<double>(m * kDof, 0.0));
  std::vector<double*> jac_ptrs;
  for (auto& j : jac) jac_ptrs.push_back(j.data());
  std::vector<double> r(m);
  ASSERT_TRUE(f.Evaluate(params.data(), r.data(), jac_ptrs.data()));
  const double h = 1e-7;
  for (size_t b = 0; b < blocks; ++b) {
    for (int k = 0; k < kDof; ++k) {
      const double saved = x[b][k];
      std::vector<double> rp(m), rm(m);
      x[b][k] = saved + h;
      ASSERT_TRUE(f.Evaluate(params.data(), rp.data(), nullptr));
      x[b][k] = saved - h;
      ASSERT_TRUE(f.Evaluate(params.data(), rm.data(), nullptr));
      x[b][k] = saved;
      for (int i = 0; i < m; ++i)
        EXPECT_NEAR(jac[b][i * kDof + k], (rp[i] - rm[i]) / (2 * h), tol) << "block " << b << " residual " << i << " joint " << k;
    }
  }
}

// A two-waypoint block with affine rows on both waypoints, rows on x_b alone and hinges on either side
// of their kinks: every residual against its definition, the Jacobians against finite differences.
TEST(LinearizedBlock, TwoWaypointRowsAndHingesMatchTheirDefinitions) {
  std::mt19937_64 rng(7);
  int active = 0, inactive = 0;
  LinearizedBlock f(/*two_waypoints=*/true);
  for (int trial = 0; trial < 20; ++trial) {
    const JointVector x0_a = RandomJoints(rng, 1.0), x0_b = RandomJoints(rng, 1.0);
    const JointVector x_a = x0_a + RandomJoints(rng, 0.05), x_b = x0_b + RandomJoints(rng, 0.05);
    const double scale = 3.0;
    f.Reset(x0_a, x0_b, scale);
    const int rows = 12;
    const Eigen::VectorXd r0 = Eigen::VectorXd::Random(rows), r0b = Eigen::VectorXd::Random(3);
    const LinearizedBlock::Rows A = LinearizedBlock::Rows::Random(rows, kDof), B = LinearizedBlock::Rows::Random(rows, kDof);
    const LinearizedBlock::Rows Bb = LinearizedBlock::Rows::Random(3, kDof);
    f.AddAffine(r0, A, B);
    f.AddAffineB(r0b, Bb);
    std::vector<double> expected_hinges;
    std::vector<bool> near_kink;
    for (int h = 0; h < 4; ++h) {
      const RowVector g_a = RandomJoints(rng, 1.0).transpose(), g_b = RandomJoints(rng, 1.0).transpose();
      const double c = std::uniform_real_distribution<double>(-0.02, 0.02)(rng);
      const bool on_b_only = h == 3;
      if (on_b_only) f.AddHingeB(c, g_b);
      else f.AddHinge(c, g_a, g_b);
      const double v = c - (on_b_only ? 0.0 : g_a.dot(x_a - x0_a)) - g_b.dot(x_b - x0_b);  // linearized violation (m)
      expected_hinges.push_back(scale * std::max(0.0, v));
      near_kink.push_back(std::abs(v) < 1e-5);  // finite differences would straddle the kink
      ++(v > 0 ? active : inactive);
    }
    f.Finish();
    ASSERT_EQ(f.num_residuals(), rows + 3 + 4);
    std::vector<double> r(f.num_residuals());
    const double* p[] = {x_a.data(), x_b.data()};
    ASSERT_TRUE(f.Evaluate(p, r.data(), nullptr));
    const Eigen::VectorXd affine = r0 + A * (x_a - x0_a) + B * (x_b - x0_b), affine_b = r0b + Bb * (x_b - x0_b);
    for (int j = 0; j < rows; ++j) EXPECT_NEAR(r[j], affine[j], 1e-12);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(r[rows + j], affine_b[j], 1e-12);
    for (int h = 0; h < 4; ++h) EXPECT_NEAR(r[rows + 3 + h], expected_hinges[h], 1e-14);
    if (std::find(near_kink.begin(), near_kink.end(), true) == near_kink.end())
      ExpectJacobiansMatchFiniteDifferences(f, {x_a, x_b}, 1e-6);
  }
  EXPECT_GE(active, 10);
  EXPECT_GE(inactive, 10);
}

// A one-waypoint block (x_a is the constant start) reads x_b alone; a refill replaces every row.
TEST(LinearizedBlock, OneWaypointBlockAndRefill) {
  std::mt19937_64 rng(8);
  LinearizedBlock f(/*two_waypoints=*/false);
  ASSERT_EQ(f.parameter_block_sizes().size(), 1u);
  const JointVector x0 = RandomJoints(rng, 1.0), x = x0 + RandomJoints(rng, 0.05);
  const RowVector g = RandomJoints(rng, 1.0).transpose();
  f.Reset(JointVector::Zero(), x0, 2.0);
  const Eigen::VectorXd r0 = Eigen::VectorXd::Random(5);
  const LinearizedBlock::Rows B = LinearizedBlock::Rows::Random(5, kDof);
  f.AddAffineB(r0, B);
  f.AddHingeB(0.5, g);  // active for any small step
  f.Finish();
  ASSERT_EQ(f.num_residuals(), 6);
  std::vector<double> r(6);
  const double* p[] = {x.data()};
  ASSERT_TRUE(f.Evaluate(p, r.data(), nullptr));
  const Eigen::VectorXd affine = r0 + B * (x - x0);
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(r[j], affine[j], 1e-12);
  EXPECT_NEAR(r[5], 2.0 * (0.5 - g.dot(x - x0)), 1e-14);
  ExpectJacobiansMatchFiniteDifferences(f, {x}, 1e-6);

  f.Reset(JointVector::Zero(), x, 2.0);  // relinearized at x: one hinge, no affine rows
  f.AddHingeB(-0.5, g);                  // inactive near x
  f.Finish();
  ASSERT_EQ(f.num_residuals(), 1);
  ASSERT_TRUE(f.Evaluate(p, r.data(), nullptr));
  EXPECT_EQ(r[0], 0.0);
}

}  // namespace
}  // namespace switchopt
