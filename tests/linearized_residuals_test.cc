// The convexified subproblem's Ceres cost function (planner/trajopt/linearized_residuals.h): residuals against
// their definitions, and the Jacobians Ceres is given against central finite differences, on both sides
// of the hinges' kinks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "planner/trajopt/linearized_residuals.h"
#include "planner/trajopt/trajectory.h"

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


// One chain of waypoints 1..n-1 (waypoint 0 constant) as SqpSolver builds it: one LinearizedBlock per
// segment, block k on (x_{k-1}, x_k), block 1 on x_1 alone. FillChain writes one random linearization
// (x0, affine rows, and a number of hinges that depends on `round`, so the active set changes between
// rounds, some blocks with none) and returns x0.
struct Chain {
  explicit Chain(int n) : x(n, JointVector::Zero()) {
    for (int k = 0; k < n; ++k) blocks.push_back(std::make_unique<LinearizedBlock>(/*two_waypoints=*/k >= 2));
  }
  void AddTo(ceres::Problem* p) {
    for (size_t i = 1; i < x.size(); ++i) p->AddParameterBlock(x[i].data(), kDof);
    for (size_t k = 1; k < x.size(); ++k) {
      if (k >= 2) p->AddResidualBlock(blocks[k].get(), nullptr, x[k - 1].data(), x[k].data());
      else p->AddResidualBlock(blocks[k].get(), nullptr, x[k].data());
    }
  }
  std::vector<std::unique_ptr<LinearizedBlock>> blocks;
  Trajectory x;
};

Trajectory FillChain(Chain* chain, int round) {
  std::mt19937_64 rng(100 + round);
  const int n = static_cast<int>(chain->x.size());
  Trajectory x0(n);
  for (JointVector& q : x0) q = RandomJoints(rng, 1.0);
  for (int k = 1; k < n; ++k) {
    LinearizedBlock& b = *chain->blocks[k];
    b.Reset(x0[k - 1], x0[k], /*hinge_scale=*/std::sqrt(2.0 * 100.0));
    // From rng (Eigen's Random draws from std::rand: not reproducible per round).
    LinearizedBlock::Rows A(kDof, kDof), B(kDof, kDof);
    for (int j = 0; j < kDof; ++j) {
      A.row(j) = RandomJoints(rng, 1.0).transpose();
      B.row(j) = RandomJoints(rng, 1.0).transpose();
    }
    const Eigen::VectorXd r0 = RandomJoints(rng, 1.0);
    if (b.two_waypoints()) b.AddAffine(r0, A, B);
    else b.AddAffineB(r0, B);
    const int hinges = (round * 5 + k * 3) % 7;  // 0..6, a different count per block and round
    for (int h = 0; h < hinges; ++h) {
      const double c = std::uniform_real_distribution<double>(-0.05, 0.05)(rng);
      const RowVector g_a = RandomJoints(rng, 1.0).transpose(), g_b = RandomJoints(rng, 1.0).transpose();
      if (b.two_waypoints() && h % 2 == 0) b.AddHinge(c, g_a, g_b);
      else b.AddHingeB(c, g_b);
    }
    b.Finish();
  }
  return x0;
}

// Solves the chain's problem from x0 inside the box |x - x0| <= box; returns Ceres' final cost.
double SolveChain(ceres::Problem* p, Chain* chain, const Trajectory& x0, double box) {
  for (size_t i = 1; i < x0.size(); ++i) {
    chain->x[i] = x0[i];
    for (int k = 0; k < kDof; ++k) {
      p->SetParameterLowerBound(chain->x[i].data(), k, x0[i][k] - box);
      p->SetParameterUpperBound(chain->x[i].data(), k, x0[i][k] + box);
    }
  }
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  o.max_num_iterations = 6;  // SqpSolver's default: solves stopped early must agree too
  o.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(o, p, &summary);
  EXPECT_NE(summary.termination_type, ceres::FAILURE) << summary.message;
  return summary.final_cost;
}

// SqpSolver keeps one Ceres problem and refills its blocks in place, with a number of rows that changes at
// every linearization (collision pairs come and go) and new trust-box bounds: every solve must give what a
// problem built afresh from the same rows gives (Ceres must read the new row counts and bounds each time).
TEST(LinearizedBlock, PersistentProblemSolvesLikeAFreshOneAsRowCountsChange) {
  const int n = 6;
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  Chain persistent(n);
  FillChain(&persistent, 0);
  ceres::Problem problem(po);
  persistent.AddTo(&problem);
  for (int round = 0; round < 8; ++round) {
    const double box = 0.02 * (1 + round % 3);
    const Trajectory x0 = FillChain(&persistent, round);
    const double cost = SolveChain(&problem, &persistent, x0, box);
    Chain fresh(n);
    FillChain(&fresh, round);
    ceres::Problem fresh_problem(po);
    fresh.AddTo(&fresh_problem);
    const double fresh_cost = SolveChain(&fresh_problem, &fresh, x0, box);
    EXPECT_NEAR(cost, fresh_cost, 1e-9 * (1 + fresh_cost)) << "round " << round;
    for (int i = 1; i < n; ++i)
      EXPECT_LT((persistent.x[i] - fresh.x[i]).cwiseAbs().maxCoeff(), 1e-9) << "round " << round << " waypoint " << i;
  }
}

}  // namespace
}  // namespace switchopt
