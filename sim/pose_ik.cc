#include "sim/pose_ik.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "models/pose_math.h"

namespace switchopt {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using ArmJacobian = Eigen::Matrix<double, 6, kArmDof>;
using ArmStep = Eigen::Matrix<double, kArmDof, 1>;

constexpr double kMinDamping = 1e-6;
constexpr double kMaxDamping = 10.0;

// Weighted 6-D error: [p_target - p; w * rotation vector of R_target R^T] (world frame).
Vector6 WeightedError(const Pose& T, const Pose& target, double w) {
  Vector6 e;
  e.head<3>() = target.position - T.position;
  const Eigen::AngleAxisd aa(target.rotation * T.rotation.conjugate());
  double angle = aa.angle();
  Eigen::Vector3d axis = aa.axis();
  if (angle > M_PI) {  // shortest rotation
    angle = 2 * M_PI - angle;
    axis = -axis;
  }
  e.tail<3>() = w * angle * axis;
  return e;
}

// The torso + arm columns of the frame Jacobian, its angular rows weighted like WeightedError's.
ArmJacobian WeightedJacobian(const FrameJacobian& full, double w) {
  ArmJacobian J;
  J.topRows<3>() = full.topRows<3>().leftCols<kArmDof>();
  J.bottomRows<3>() = w * full.bottomRows<3>().leftCols<kArmDof>();
  return J;
}

// Solves A y = b for a symmetric positive definite A by Cholesky, written out for a fixed size: at 6 x 6
// Eigen's LLT spends most of its time in size-generic code (a third of an IK iteration, profiled). False,
// y untouched, when a pivot is not positive.
template <int N>
bool CholeskySolve(Eigen::Matrix<double, N, N> A, const Eigen::Matrix<double, N, 1>& b, Eigen::Matrix<double, N, 1>* y) {
  double inv_diagonal[N];  // 1 / L(j, j): one division per column, the rest multiplications
  for (int j = 0; j < N; ++j) {  // A's lower triangle becomes L (A = L L^T)
    double d = A(j, j);
    for (int k = 0; k < j; ++k) d -= A(j, k) * A(j, k);
    if (!(d > 0)) return false;
    inv_diagonal[j] = 1.0 / std::sqrt(d);
    for (int i = j + 1; i < N; ++i) {
      double v = A(i, j);
      for (int k = 0; k < j; ++k) v -= A(i, k) * A(j, k);
      A(i, j) = v * inv_diagonal[j];
    }
  }
  Eigen::Matrix<double, N, 1> z = b;
  for (int i = 0; i < N; ++i) {  // L z = b
    for (int k = 0; k < i; ++k) z[i] -= A(i, k) * z[k];
    z[i] *= inv_diagonal[i];
  }
  for (int i = N - 1; i >= 0; --i) {  // L^T y = z
    for (int k = i + 1; k < N; ++k) z[i] -= A(k, i) * z[k];
    z[i] *= inv_diagonal[i];
  }
  *y = z;
  return true;
}

// (J J^T + lambda^2 I) y = e: written-out Cholesky at the pose IK's fixed 6 rows, Eigen's LLT for Step's
// dynamic rows; LDLT's pivoting only should rounding make Cholesky fail.
template <int Rows>
Eigen::Matrix<double, Rows, 1> SolveDamped(const Eigen::Matrix<double, Rows, Rows>& A, const Eigen::Matrix<double, Rows, 1>& e) {
  Eigen::Matrix<double, Rows, 1> y;
  if constexpr (Rows != Eigen::Dynamic) {
    if (CholeskySolve<Rows>(A, e, &y)) return y;
  } else {
    const Eigen::LLT<Eigen::Matrix<double, Rows, Rows>> llt(A);
    if (llt.info() == Eigen::Success) return llt.solve(e);
  }
  return A.ldlt().solve(e);
}

// The damped-least-squares step dq = J^T (J J^T + lambda^2 I)^-1 e of torso + arm at q, no joint moving
// more than max_step. Joints pinned at a limit that the step pushes further out are dropped and the step
// re-solved without them: otherwise a pinned joint (typically the torso at its top) keeps taking its share
// of the motion and the clamp throws it away, so the frame never quite arrives. Solve instantiates it with
// the 6 pose rows (fixed size), Step with the pose and the stacked rows (Eigen::Dynamic).
template <int Rows>
ArmStep DampedStep(Eigen::Matrix<double, Rows, kArmDof> J, const Eigen::Matrix<double, Rows, 1>& e, double lambda,
                   const JointVector& q, const JointVector& lower, const JointVector& upper, double max_step) {
  using Square = Eigen::Matrix<double, Rows, Rows>;
  ArmStep dq;
  for (int pass = 0; pass < 2; ++pass) {
    // lazyProduct: the 6 x 8 x 6 product coefficient-wise (Eigen's default picks its blocked GEMM at this
    // size). A is symmetric positive definite (lambda > 0).
    Square A = J.lazyProduct(J.transpose());
    A.diagonal().array() += lambda * lambda;
    dq = J.transpose() * SolveDamped<Rows>(A, e);
    bool dropped = false;
    for (int i = 0; i < kArmDof; ++i)
      if ((q[i] <= lower[i] && dq[i] < 0) || (q[i] >= upper[i] && dq[i] > 0)) {
        J.col(i).setZero();
        dropped = true;
      }
    if (!dropped) break;
  }
  const double biggest = dq.cwiseAbs().maxCoeff();
  if (biggest > max_step) dq *= max_step / biggest;
  return dq;
}

}  // namespace

std::string PoseIkOptions::Validate() const {
  if (!(position_tolerance_m > 0 && position_tolerance_m < 0.1)) return "position_tolerance_m must be in (0, 0.1)";
  if (!(orientation_tolerance_rad > 0 && orientation_tolerance_rad < 1)) return "orientation_tolerance_rad must be in (0, 1)";
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (!(orientation_weight_m_per_rad > 0 && std::isfinite(orientation_weight_m_per_rad)))
    return "orientation_weight_m_per_rad must be > 0";
  if (!(initial_damping >= kMinDamping && initial_damping <= kMaxDamping)) return "initial_damping must be in [1e-6, 10]";
  if (!(max_step > 0 && max_step <= 3.2)) return "max_step must be in (0, 3.2]";
  if (stall_window < 1) return "stall_window must be >= 1";
  if (!(stall_ratio > 0 && stall_ratio <= 1)) return "stall_ratio must be in (0, 1]";
  return "";
}

PoseError PoseErrorOf(const Pose& T_world_frame, const Pose& T_world_target) {
  return {(T_world_target.position - T_world_frame.position).norm(),
          AngleBetween(T_world_frame.rotation, T_world_target.rotation)};
}

PoseIk::PoseIk(const World& world, const PoseIkOptions& options)
    : options_(options), chain_(world), lower_(world.lower_limits()), upper_(world.upper_limits()) {
  if (const std::string why = options.Validate(); !why.empty()) throw std::invalid_argument("IK options: " + why);
}

PoseIk::Result PoseIk::Solve(const Pose& target, const JointVector& seed) {
  const double w = options_.orientation_weight_m_per_rad;
  Result r;
  r.q = Clamp(seed);
  chain_.SetConfiguration(r.q);
  Vector6 e = WeightedError(chain_.FramePose(), target, w);
  double lambda = options_.initial_damping;
  // Iterate to a tenth of the tolerances (LM converges quadratically there, so it costs an iteration or two)
  // so that accepted poses sit well inside them; acceptance below uses the tolerances themselves.
  auto converged = [&](const Vector6& err) {
    return err.head<3>().norm() <= 0.1 * options_.position_tolerance_m &&
           err.tail<3>().norm() <= 0.1 * w * options_.orientation_tolerance_rad;
  };
  ArmJacobian J;
  bool need_jacobian = true;
  bool chain_at_q = true;  // the chain's kinematics are r.q's (a rejected step leaves them at q_new)
  double window_start_error = e.norm();
  for (r.iterations = 0; r.iterations < options_.max_iterations && !converged(e); ++r.iterations) {
    // A seed whose error stops shrinking sits in a local minimum (often against the joint limits):
    // give up on it early so that unreachable targets stay cheap.
    if (r.iterations > 0 && r.iterations % options_.stall_window == 0) {
      if (e.norm() > options_.stall_ratio * window_start_error) break;
      window_start_error = e.norm();
    }
    if (need_jacobian) J = WeightedJacobian(chain_.Jacobian(), w);
    JointVector q_new = r.q;
    q_new.head<kArmDof>() += DampedStep<6>(J, e, lambda, r.q, lower_, upper_, options_.max_step);
    q_new = Clamp(q_new);
    chain_.SetConfiguration(q_new);
    const Vector6 e_new = WeightedError(chain_.FramePose(), target, w);
    if (e_new.squaredNorm() < e.squaredNorm()) {  // accept: trust the linear model more
      r.q = q_new;
      e = e_new;
      lambda = std::max(kMinDamping, 0.3 * lambda);
      need_jacobian = true;
      chain_at_q = true;
    } else {  // reject: damp harder from the same point
      lambda *= 4.0;
      need_jacobian = false;
      chain_at_q = false;
      if (lambda > kMaxDamping) break;  // stuck in a local minimum or against the limits
    }
  }
  if (!chain_at_q) chain_.SetConfiguration(r.q);
  r.error = PoseErrorOf(chain_.FramePose(), target);
  r.converged = r.error.position_m <= options_.position_tolerance_m && r.error.orientation_rad <= options_.orientation_tolerance_rad;
  return r;
}

JointVector PoseIk::Step(const JointVector& q_start, const Pose& target, const StackedRows& rows) {
  if (rows.G.rows() != rows.target.size()) throw std::invalid_argument("PoseIk::Step: G and target differ in rows");
  const double w = options_.orientation_weight_m_per_rad;
  const JointVector q = Clamp(q_start);
  chain_.SetConfiguration(q);
  const int n = 6 + static_cast<int>(rows.target.size());
  Eigen::Matrix<double, Eigen::Dynamic, kArmDof> J(n, kArmDof);
  Eigen::VectorXd e(n);
  J.topRows<6>() = WeightedJacobian(chain_.Jacobian(), w);
  e.head<6>() = WeightedError(chain_.FramePose(), target, w);
  J.bottomRows(n - 6) = rows.G;
  e.tail(n - 6) = rows.target;
  JointVector out = q;
  out.head<kArmDof>() += DampedStep<Eigen::Dynamic>(J, e, options_.initial_damping, q, lower_, upper_, options_.max_step);
  return Clamp(out);
}

}  // namespace switchopt
