#include "planner/trajopt/affine_chain.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace switchopt {

AffineChain::AffineChain(int num_waypoints) : n_(num_waypoints) {}

void AffineChain::Clear() { terms_.clear(); }

void AffineChain::Add(int k, const Eigen::VectorXd& r0, const Rows& A, const Rows& B) {
  terms_.push_back({k, r0, A, B});
}

void AffineChain::AddB(int k, const Eigen::VectorXd& r0, const Rows& B) { terms_.push_back({k, r0, Rows(), B}); }

// H = R' R with R's row block k = [E_k D_k] on (dx_{k-1}, dx_k), from the last waypoint down; R' z = g.
// False when a pivot block is not safely positive definite.
bool AffineChain::Factor(std::vector<Square>* E, std::vector<Square>* D, std::vector<JointVector>* z,
                         double* s) const {
  // H's diagonal blocks Hd[i] (waypoint i), sub-diagonal blocks Hl[k] = H_{k, k-1}, g and c.
  std::vector<Square> Hd(n_, Square::Zero()), Hl(n_, Square::Zero());
  std::vector<JointVector> g(n_, JointVector::Zero());
  double c = 0;
  for (const Term& t : terms_) {
    Hd[t.k].noalias() += t.B.transpose() * t.B;
    g[t.k].noalias() += t.B.transpose() * t.r0;
    if (t.A.rows() > 0) {
      Hd[t.k - 1].noalias() += t.A.transpose() * t.A;
      Hl[t.k].noalias() += t.B.transpose() * t.A;
      g[t.k - 1].noalias() += t.A.transpose() * t.r0;
    }
    c += 0.5 * t.r0.squaredNorm();
  }
  E->assign(n_, Square::Zero());
  D->assign(n_, Square::Zero());
  z->assign(n_, JointVector::Zero());
  double zz = 0;
  for (int k = n_ - 1; k >= 1; --k) {
    Square S = Hd[k];
    JointVector rhs = g[k];
    if (k + 1 < n_) {
      S.noalias() -= (*E)[k + 1].transpose() * (*E)[k + 1];
      rhs.noalias() -= (*E)[k + 1].transpose() * (*z)[k + 1];
    }
    const Eigen::LLT<Square> llt(S);
    if (llt.info() != Eigen::Success) return false;
    // A pivot far below the block's scale would amplify rounding into E and z: keep the rows instead.
    const JointVector pivots = llt.matrixLLT().diagonal();
    if (!(pivots.minCoeff() * pivots.minCoeff() > 1e-12 * S.diagonal().maxCoeff())) return false;
    (*D)[k] = llt.matrixU();
    if (k >= 2) (*E)[k] = llt.matrixL().solve(Hl[k]);
    (*z)[k] = llt.matrixL().solve(rhs);
    zz += (*z)[k].squaredNorm();
  }
  // c - 0.5 |z|^2 is the quadratic's minimum, >= 0 up to rounding.
  *s = std::sqrt(std::max(0.0, 2.0 * c - zz));
  return std::isfinite(*s);
}

bool AffineChain::Emit(bool compress, const std::vector<LinearizedBlock*>& blocks) const {
  std::vector<Square> E, D;
  std::vector<JointVector> z;
  double s = 0;
  if (compress && n_ >= 2 && Factor(&E, &D, &z, &s)) {
    for (int k = 1; k < n_; ++k) {
      if (k >= 2) blocks[k]->AddAffine(z[k], E[k], D[k]);
      else blocks[k]->AddAffineB(z[k], D[k]);
    }
    blocks[1]->AddAffineB(Eigen::VectorXd::Constant(1, s), Rows::Zero(1, kDof));
    return true;
  }
  for (const Term& t : terms_) {
    if (t.A.rows() > 0) blocks[t.k]->AddAffine(t.r0, t.A, t.B);
    else blocks[t.k]->AddAffineB(t.r0, t.B);
  }
  return false;
}

}  // namespace switchopt
