#include "planner/trajopt/linearized_residuals.h"

#include <algorithm>

namespace switchopt {

LinearizedBlock::LinearizedBlock(bool two_waypoints) : params_(two_waypoints ? 2 : 1) {
  for (int p = 0; p < params_; ++p) mutable_parameter_block_sizes()->push_back(kDof);
  set_num_residuals(0);
}

void LinearizedBlock::Reset(const JointVector& x0_a, const JointVector& x0_b, double hinge_scale) {
  if (params_ == 2) x0_ << x0_a, x0_b;
  else x0_.head<kDof>() = x0_b;
  scale_ = hinge_scale;
  r0_.clear();
  affine_.clear();
  c_.clear();
  hinge_.clear();
}

void LinearizedBlock::AppendRow(std::vector<double>* rows, const RowVector& a, const RowVector& b) const {
  if (params_ == 2) rows->insert(rows->end(), a.data(), a.data() + kDof);
  rows->insert(rows->end(), b.data(), b.data() + kDof);
}

void LinearizedBlock::AddAffine(const Eigen::VectorXd& r0, const Rows& A, const Rows& B) {
  for (Eigen::Index j = 0; j < r0.size(); ++j) {
    r0_.push_back(r0[j]);
    AppendRow(&affine_, A.row(j), B.row(j));
  }
}

void LinearizedBlock::AddAffineB(const Eigen::VectorXd& r0, const Rows& B) {
  for (Eigen::Index j = 0; j < r0.size(); ++j) {
    r0_.push_back(r0[j]);
    AppendRow(&affine_, RowVector::Zero(), B.row(j));
  }
}

void LinearizedBlock::AddHinge(double c, const RowVector& g_a, const RowVector& g_b) {
  c_.push_back(c);
  AppendRow(&hinge_, g_a, g_b);
}

void LinearizedBlock::Finish() { set_num_residuals(num_affine_rows() + num_hinges()); }

bool LinearizedBlock::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  if (params_ == 2) EvaluateImpl<2>(parameters, residuals, jacobians);
  else EvaluateImpl<1>(parameters, residuals, jacobians);
  return true;
}

template <int P>
void LinearizedBlock::EvaluateImpl(double const* const* parameters, double* residuals, double** jacobians) const {
  constexpr int W = P * kDof;
  using Row = Eigen::Map<const Eigen::Matrix<double, 1, W>>;
  Eigen::Matrix<double, W, 1> dx;
  for (int p = 0; p < P; ++p)
    dx.template segment<kDof>(p * kDof) = Eigen::Map<const JointVector>(parameters[p]) - x0_.template segment<kDof>(p * kDof);
  const int m = num_affine_rows(), h = num_hinges();
  for (int j = 0; j < m; ++j) residuals[j] = r0_[j] + Row(&affine_[j * W]).dot(dx);
  for (int j = 0; j < h; ++j) residuals[m + j] = scale_ * std::max(0.0, c_[j] - Row(&hinge_[j * W]).dot(dx));
  if (!jacobians) return;
  for (int p = 0; p < P; ++p) {
    if (!jacobians[p]) continue;
    double* J = jacobians[p];  // (m + h) x kDof, row-major
    for (int j = 0; j < m; ++j) std::copy_n(&affine_[j * W + p * kDof], kDof, J + j * kDof);
    for (int j = 0; j < h; ++j) {
      double* row = J + (m + j) * kDof;
      if (residuals[m + j] > 0) {
        const double* g = &hinge_[j * W + p * kDof];
        for (int k = 0; k < kDof; ++k) row[k] = -scale_ * g[k];
      } else {
        std::fill_n(row, kDof, 0.0);
      }
    }
  }
}

}  // namespace switchopt
