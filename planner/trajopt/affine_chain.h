// AffineChain: the affine (cost) part of a convexified SQP subproblem, gathered per segment and handed to the
// subproblem's residual blocks in as few rows as the quadratic needs.
//
// The affine residuals of segment k (waypoints k - 1 and k; k = 1 .. N-1, x_0 constant) are
// r0 + A dx_{k-1} + B dx_k. Their cost 0.5 sum |r|^2 = 0.5 dx' H dx + g' dx + c has a block-tridiagonal
// H in kDof x kDof blocks. Emit factors H = R' R from the last waypoint down (R block lower bidiagonal:
// row block k is E_k dx_{k-1} + D_k dx_k, D_k upper triangular) and writes the same quadratic as
//     0.5 sum_k |z_k + E_k dx_{k-1} + D_k dx_k|^2 + 0.5 s^2     with R' z = g, 0.5 s^2 = c - 0.5 |z|^2,
// i.e. kDof rows per segment (plus the constant row s in segment 1) instead of the 22-34 rows of the
// velocity, Cartesian, goal and standoff terms. Same cost, gradient and Gauss-Newton Hessian at every point
// (to rounding), so the subproblem's solution is unchanged; its Jacobian has about 40 % fewer rows.
// When H is not safely positive definite (a zero velocity weight leaves the fingers free), Emit writes the
// rows as they were given.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "planner/trajopt/linearized_residuals.h"

namespace switchopt {

class AffineChain {
 public:
  using Rows = LinearizedBlock::Rows;
  // Segments 1 .. num_waypoints - 1.
  explicit AffineChain(int num_waypoints);
  void Clear();
  // Rows r0 + A dx_{k-1} + B dx_k of segment k >= 2 (AddB: rows on dx_k alone, any k >= 1).
  void Add(int k, const Eigen::VectorXd& r0, const Rows& A, const Rows& B);
  void AddB(int k, const Eigen::VectorXd& r0, const Rows& B);
  // Appends the chain's rows to blocks[1 .. N-1] (blocks[k]: the residual block of segment k), compressed
  // when `compress` and H allows it. Returns whether it compressed.
  bool Emit(bool compress, const std::vector<LinearizedBlock*>& blocks) const;

 private:
  using Square = Eigen::Matrix<double, kDof, kDof>;
  struct Term {
    int k;
    Eigen::VectorXd r0;
    Rows A, B;  // A empty for rows on dx_k alone
  };
  bool Factor(std::vector<Square>* E, std::vector<Square>* D, std::vector<JointVector>* z, double* s) const;

  int n_;
  std::vector<Term> terms_;
};

}  // namespace switchopt
