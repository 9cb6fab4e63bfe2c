// AffineChain (planner/trajopt/affine_chain.h): the compressed rows give the same cost as the rows they
// replace at any point, with kDof rows per segment; a singular chain keeps its rows.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "planner/trajopt/affine_chain.h"

namespace switchopt {
namespace {

using Rows = AffineChain::Rows;

struct Blocks {
  explicit Blocks(int n) : owned(n), ptrs(n, nullptr) {
    for (int k = 1; k < n; ++k) {
      owned[k] = std::make_unique<LinearizedBlock>(k >= 2);
      ptrs[k] = owned[k].get();
      owned[k]->Reset(JointVector::Zero(), JointVector::Zero(), 1.0);
    }
  }
  void Finish() {
    for (size_t k = 1; k < owned.size(); ++k) owned[k]->Finish();
  }
  // 0.5 sum |r|^2 over every block at the step dx (dx[0] unused: x_0 is constant).
  double Cost(const std::vector<JointVector>& dx) const {
    double c = 0;
    for (size_t k = 1; k < owned.size(); ++k) {
      std::vector<double> r(owned[k]->num_residuals());
      const double* p2[] = {dx[k - 1].data(), dx[k].data()};
      const double* p1[] = {dx[k].data()};
      EXPECT_TRUE(owned[k]->Evaluate(k >= 2 ? p2 : p1, r.data(), nullptr));
      for (double v : r) c += 0.5 * v * v;
    }
    return c;
  }
  int Rows() const {
    int m = 0;
    for (size_t k = 1; k < owned.size(); ++k) m += owned[k]->num_residuals();
    return m;
  }
  std::vector<std::unique_ptr<LinearizedBlock>> owned;
  std::vector<LinearizedBlock*> ptrs;
};

// A chain like the SQP's: velocity-like rows on every segment (which make H positive definite), 12 random
// rows per segment on both waypoints and a goal-like block of 12 rows on the last one.
AffineChain RandomChain(int n, double velocity_weight) {
  AffineChain chain(n);
  const Rows I = velocity_weight * Rows::Identity(kDof, kDof);
  for (int k = 1; k < n; ++k) {
    const Rows A = Rows::Random(12, kDof), B = Rows::Random(12, kDof);
    const Eigen::VectorXd r0 = Eigen::VectorXd::Random(12), v0 = Eigen::VectorXd::Random(kDof);
    if (k == 1) {
      chain.AddB(1, v0, I);
      chain.AddB(1, r0, B);
    } else {
      chain.Add(k, v0, -I, I);
      chain.Add(k, r0, A, B);
    }
  }
  chain.AddB(n - 1, Eigen::VectorXd::Random(12), Rows::Random(12, kDof));
  return chain;
}

TEST(AffineChain, CompressedRowsKeepTheCostEverywhere) {
  std::mt19937_64 rng(3);
  const int n = 12;
  const AffineChain chain = RandomChain(n, 0.5);
  Blocks raw(n), packed(n);
  EXPECT_FALSE(chain.Emit(false, raw.ptrs));
  EXPECT_TRUE(chain.Emit(true, packed.ptrs));
  raw.Finish();
  packed.Finish();
  EXPECT_EQ(packed.Rows(), (n - 1) * kDof + 1);  // kDof per segment and the constant row
  EXPECT_GT(raw.Rows(), packed.Rows());
  std::normal_distribution<double> step(0.0, 0.3);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<JointVector> dx(n, JointVector::Zero());
    if (trial > 0)
      for (int i = 1; i < n; ++i)
        for (int j = 0; j < kDof; ++j) dx[i][j] = step(rng);
    const double a = raw.Cost(dx), b = packed.Cost(dx);
    EXPECT_NEAR(a, b, 1e-10 * a) << "trial " << trial;
  }
}

TEST(AffineChain, SingularChainKeepsItsRows) {
  const int n = 6;
  // No velocity rows and 3 rows per segment: H has rank 3 per waypoint at most.
  AffineChain chain(n);
  for (int k = 1; k < n; ++k) chain.AddB(k, Eigen::VectorXd::Random(3), Rows::Random(3, kDof));
  Blocks blocks(n);
  EXPECT_FALSE(chain.Emit(true, blocks.ptrs));
  blocks.Finish();
  EXPECT_EQ(blocks.Rows(), (n - 1) * 3);
}

}  // namespace
}  // namespace switchopt
