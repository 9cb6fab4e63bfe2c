// The Ceres cost function of a convexified SQP subproblem (TrajOpt's scheme on Ceres): every residual is
// affine in the waypoints, linearized at the current trajectory x0 (dx = x - x0), and collision constraints
// enter as squared hinges.
//
// LinearizedBlock holds every linearized row that involves the waypoints a = k - 1 and b = k of one segment
// (or only b, when a is the constant start q_0), as one Ceres residual block:
//   affine rows:  r0 + A dx_a + B dx_b
//   hinge rows:   scale * max(0, c - g_a dx_a - g_b dx_b)    (Ceres' cost: 0.5 scale^2 max(0, h)^2)
// A subproblem of N waypoints is N - 1 such blocks. The blocks are refilled in place at every SQP step
// (Reset, then Add*): the Ceres problem that holds them is built once per solver, and only the number of
// rows changes between solves, which Ceres reads from the cost function at the start of every Solve.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <vector>

#include "models/tiago_setup.h"

namespace switchopt {

class LinearizedBlock : public ceres::CostFunction {
 public:
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, kDof, Eigen::RowMajor>;
  using RowVector = Eigen::Matrix<double, 1, kDof>;

  // `two_waypoints`: the block's parameters are (x_a, x_b); else x_b alone (x_a is constant).
  explicit LinearizedBlock(bool two_waypoints);

  // Starts a new linearization at (x0_a, x0_b) with no rows; x0_a is ignored in a one-waypoint block.
  // `hinge_scale` multiplies every hinge row (sqrt(2 penalty)).
  void Reset(const JointVector& x0_a, const JointVector& x0_b, double hinge_scale);
  // Affine rows r0 + A dx_a + B dx_b (A, B: rows x kDof). A is dropped in a one-waypoint block: pass it
  // only where x_a is a parameter (AddAffineB for rows on x_b alone).
  void AddAffine(const Eigen::VectorXd& r0, const Rows& A, const Rows& B);
  void AddAffineB(const Eigen::VectorXd& r0, const Rows& B);
  // One hinge row: scale * max(0, c - g_a dx_a - g_b dx_b); g_a dropped in a one-waypoint block.
  void AddHinge(double c, const RowVector& g_a, const RowVector& g_b);
  void AddHingeB(double c, const RowVector& g_b) { AddHinge(c, RowVector::Zero(), g_b); }
  // Sets the residual count Ceres sees; call after the last Add* of a linearization.
  void Finish();

  int num_affine_rows() const { return static_cast<int>(r0_.size()); }
  int num_hinges() const { return static_cast<int>(c_.size()); }
  bool two_waypoints() const { return params_ == 2; }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  template <int P>
  void EvaluateImpl(double const* const* parameters, double* residuals, double** jacobians) const;
  void AppendRow(std::vector<double>* rows, const RowVector& a, const RowVector& b) const;

  int params_;                 // 1 or 2 parameter blocks of kDof
  double scale_ = 1.0;
  Eigen::Matrix<double, 2 * kDof, 1> x0_ = Eigen::Matrix<double, 2 * kDof, 1>::Zero();  // [x0_a; x0_b] or [x0_b; 0]
  // Row-major rows of width params_ * kDof: [A B] (or [B]) for the affine rows, [g_a g_b] for the hinges.
  std::vector<double> r0_, affine_, c_, hinge_;
};

}  // namespace switchopt
