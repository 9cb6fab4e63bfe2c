// Ceres cost functions for one convexified SQP subproblem (TrajOpt's scheme on Ceres): every residual is
// affine in the waypoints, r(x) = r0 + sum_k A_k (x_k - x0_k), linearized at the current trajectory x0;
// collision constraints enter as squared hinges: residual sqrt(2 penalty) max(0, c - a (x - x0)).
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <vector>

#include "models/tiago_setup.h"

namespace switchopt {

class AffineResidual : public ceres::CostFunction {
 public:
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, kDof, Eigen::RowMajor>;
  // One block per parameter (a waypoint); blocks[k] is rows x kDof, x0[k] the linearization point.
  AffineResidual(Eigen::VectorXd r0, std::vector<Matrix> blocks, std::vector<JointVector> x0);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;
  // 0.5 |r(x)|^2, matching Ceres' cost, at the given parameter values.
  double HalfSquaredNorm(const std::vector<const double*>& parameters) const;

 private:
  Eigen::VectorXd r0_;
  std::vector<Matrix> blocks_;
  std::vector<JointVector> x0_;
};

// h(x) = c - a (x - x0) (m); residual scale * max(0, h), so Ceres' cost is 0.5 scale^2 max(0, h)^2.
class HingeResidual : public ceres::SizedCostFunction<1, kDof> {
 public:
  HingeResidual(double c, const Eigen::Matrix<double, 1, kDof>& a, const JointVector& x0, double scale)
      : c_(c), a_(a), x0_(x0), scale_(scale) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;
  double Violation(const double* x) const;  // max(0, h(x))

 private:
  double c_;
  Eigen::Matrix<double, 1, kDof> a_;
  JointVector x0_;
  double scale_;
};

}  // namespace switchopt
