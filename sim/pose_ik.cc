#include "sim/pose_ik.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <random>
#include <stdexcept>

#include "models/pose_math.h"
#include "sim/seeded_stream.h"

namespace switchopt {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using ArmJacobian = Eigen::Matrix<double, 6, kArmDof>;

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

}  // namespace

std::string IkOptions::Validate() const {
  if (!(position_tolerance_m > 0 && position_tolerance_m < 0.1)) return "position_tolerance_m must be in (0, 0.1)";
  if (!(orientation_tolerance_rad > 0 && orientation_tolerance_rad < 1)) return "orientation_tolerance_rad must be in (0, 1)";
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (seeds < 1) return "seeds must be >= 1";
  if (!(orientation_weight_m_per_rad > 0 && std::isfinite(orientation_weight_m_per_rad)))
    return "orientation_weight_m_per_rad must be > 0";
  if (!(initial_damping >= kMinDamping && initial_damping <= kMaxDamping)) return "initial_damping must be in [1e-6, 10]";
  if (!(max_step > 0 && max_step <= 3.2)) return "max_step must be in (0, 3.2]";
  if (stall_window < 1) return "stall_window must be >= 1";
  if (!(stall_ratio > 0 && stall_ratio <= 1)) return "stall_ratio must be in (0, 1]";
  if (standoff_seeds < 1) return "standoff_seeds must be >= 1";
  if (!(standoff_perturbation >= 0 && standoff_perturbation < 3.2)) return "standoff_perturbation must be in [0, 3.2)";
  if (!(max_standoff_distance > 0 && std::isfinite(max_standoff_distance))) return "max_standoff_distance must be > 0";
  return "";
}

PoseError PoseErrorOf(const Pose& T_world_frame, const Pose& T_world_target) {
  return {(T_world_target.position - T_world_frame.position).norm(),
          AngleBetween(T_world_frame.rotation, T_world_target.rotation)};
}

IkSolver::IkSolver(const World& world, const CollisionMargins& margins, const std::string& target_object,
                   const IkOptions& options)
    : world_(world), options_(options), kin_(world), chain_(world), collisions_(world, margins, target_object),
      site_(world.FrameSite(world.grasp_frame())), lower_(world.lower_limits()), upper_(world.upper_limits()) {
  if (const std::string why = options.Validate(); !why.empty()) throw std::invalid_argument("IK options: " + why);
  if (const std::string why = margins.Validate(); !why.empty()) throw std::invalid_argument("collision margins: " + why);
  // Reach bound: body origins lie on their joints' axes (URDF: joint frame = child frame), so the distance
  // between consecutive origins along the chain never changes; their sum bounds the reach.
  const mjModel* m = world.model();
  const std::string& shoulder_link = world.group().shoulder_link;
  const int shoulder = mj_name2id(m, mjOBJ_BODY, shoulder_link.c_str());
  if (shoulder < 0) throw std::runtime_error("robot model has no body " + shoulder_link);
  const mjData* d = kin_.data();
  int b = m->site_bodyid[site_];
  reach_m_ = (Eigen::Vector3d(d->site_xpos + 3 * site_) - Eigen::Vector3d(d->xpos + 3 * b)).norm();
  for (; b != shoulder; b = m->body_parentid[b]) {
    if (b <= 0) throw std::runtime_error(world.grasp_frame() + " is not below " + shoulder_link);
    reach_m_ += (Eigen::Vector3d(d->xpos + 3 * b) - Eigen::Vector3d(d->xpos + 3 * m->body_parentid[b])).norm();
  }
  JointVector q = world.start_configuration();
  q[0] = lower_[0];
  kin_.SetConfiguration(q);
  shoulder_low_ = Eigen::Vector3d(d->xpos + 3 * shoulder);
  q[0] = upper_[0];
  kin_.SetConfiguration(q);
  shoulder_high_ = Eigen::Vector3d(d->xpos + 3 * shoulder);
}

JointVector IkSolver::Clamp(JointVector q) const { return q.cwiseMax(lower_).cwiseMin(upper_); }

bool IkSolver::OutOfReach(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d s = shoulder_high_ - shoulder_low_;
  const double t = s.squaredNorm() > 0 ? std::clamp((p - shoulder_low_).dot(s) / s.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (shoulder_low_ + t * s)).norm() > reach_m_ + 1e-6;
}

IkSolver::PoseResult IkSolver::SolvePose(const Pose& target, const JointVector& seed) {
  const double w = options_.orientation_weight_m_per_rad;
  PoseResult r;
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
  double window_start_error = e.norm();
  for (r.iterations = 0; r.iterations < options_.max_iterations && !converged(e); ++r.iterations) {
    // A seed whose error stops shrinking sits in a local minimum (often against the joint limits):
    // give up on it early so that unreachable targets stay cheap.
    if (r.iterations > 0 && r.iterations % options_.stall_window == 0) {
      if (e.norm() > options_.stall_ratio * window_start_error) break;
      window_start_error = e.norm();
    }
    if (need_jacobian) {
      const FrameJacobian full = chain_.Jacobian();
      J.topRows<3>() = full.topRows<3>().leftCols<kArmDof>();
      J.bottomRows<3>() = w * full.bottomRows<3>().leftCols<kArmDof>();
    }
    // Joints pinned at a limit are dropped where the unconstrained step would push them further out.
    ArmJacobian Jf = J;
    Eigen::Matrix<double, kArmDof, 1> dq;
    for (int pass = 0; pass < 2; ++pass) {
      const Eigen::Matrix<double, 6, 6> A = Jf * Jf.transpose() + lambda * lambda * Eigen::Matrix<double, 6, 6>::Identity();
      dq = Jf.transpose() * A.ldlt().solve(e);
      bool dropped = false;
      for (int i = 0; i < kArmDof; ++i)
        if ((r.q[i] <= lower_[i] && dq[i] < 0) || (r.q[i] >= upper_[i] && dq[i] > 0)) {
          Jf.col(i).setZero();
          dropped = true;
        }
      if (!dropped) break;
    }
    const double biggest = dq.cwiseAbs().maxCoeff();
    if (biggest > options_.max_step) dq *= options_.max_step / biggest;
    JointVector q_new = r.q;
    q_new.head<kArmDof>() += dq;
    q_new = Clamp(q_new);
    chain_.SetConfiguration(q_new);
    const Vector6 e_new = WeightedError(chain_.FramePose(), target, w);
    if (e_new.squaredNorm() < e.squaredNorm()) {  // accept: trust the linear model more
      r.q = q_new;
      e = e_new;
      lambda = std::max(kMinDamping, 0.3 * lambda);
      need_jacobian = true;
    } else {  // reject: damp harder from the same point
      lambda *= 4.0;
      need_jacobian = false;
      if (lambda > kMaxDamping) break;  // stuck in a local minimum or against the limits
    }
  }
  chain_.SetConfiguration(r.q);
  r.error = PoseErrorOf(chain_.FramePose(), target);
  r.converged = r.error.position_m <= options_.position_tolerance_m && r.error.orientation_rad <= options_.orientation_tolerance_rad;
  return r;
}

std::string IkSolver::CollisionAt(const JointVector& q) {
  if (!options_.check_collisions) return "";
  kin_.SetConfiguration(q);
  collisions_.Query(kin_, false, &pairs_);
  const ContactPair* worst = nullptr;
  for (const ContactPair& p : pairs_)
    if (p.violation_m() > 0 && (!worst || p.violation_m() > worst->violation_m())) worst = &p;
  if (!worst) return "";
  const mjModel* m = world_.model();
  return GeomName(m, worst->geom_a) + " vs " + GeomName(m, worst->geom_b) + " at " +
         std::to_string(worst->distance_m * 1000).substr(0, 6) + " mm (margin " +
         std::to_string(worst->safety_margin_m * 1000).substr(0, 5) + " mm)";
}

bool IkSolver::SolveStandoff(const Pose& T_world_standoff, const JointVector& q_grasp, uint64_t seed_key,
                             PoseResult* best, std::string* failure) {
  std::mt19937_64 rng(SplitMix64(seed_key ^ 0x5bd1e995ULL));
  double best_distance = std::numeric_limits<double>::infinity();
  for (int s = 0; s < options_.standoff_seeds; ++s) {
    JointVector seed = q_grasp;
    seed.tail<kDof - kArmDof>().setZero();  // fingers closed at the standoff
    if (s > 0)
      for (int i = 0; i < kArmDof; ++i) seed[i] += UniformDraw(rng, -1, 1) * options_.standoff_perturbation;
    const PoseResult r = SolvePose(T_world_standoff, seed);
    const double distance = (r.q - q_grasp).head<kArmDof>().norm();
    if (!r.converged) {
      *failure = "standoff: no IK solution within tolerances";
    } else if (distance > options_.max_standoff_distance) {
      *failure = "standoff: solution " + std::to_string(distance).substr(0, 5) + " away from the grasp in joint space";
    } else if (const std::string hit = CollisionAt(r.q); !hit.empty()) {
      *failure = "standoff: collision " + hit;
    } else if (distance < best_distance) {
      best_distance = distance;
      *best = r;
      if (s == 0) return true;  // the local solution from the grasp itself: nothing is closer in practice
    }
  }
  return best_distance < std::numeric_limits<double>::infinity();
}

IkSolution IkSolver::SolveGrasp(const Pose& T_world_grasp, const Pose& T_world_standoff, double opening_m,
                                uint64_t seed_key) {
  IkSolution out;
  if (OutOfReach(T_world_grasp.position) || OutOfReach(T_world_standoff.position)) {
    out.failure = "out of reach of the arm";
    return out;
  }
  const double travel = std::clamp(0.5 * opening_m, lower_[kFingerIndex0], upper_[kFingerIndex0]);
  std::mt19937_64 rng(SplitMix64(seed_key));
  // The reported failure is the furthest any seed got: standoff > collision at the grasp > no convergence.
  int unconverged = 0;
  std::string grasp_collision, standoff_failure;
  for (int s = 0; s < options_.seeds; ++s) {
    JointVector seed = world_.start_configuration();
    if (s > 0)
      for (int i = 0; i < kArmDof; ++i) seed[i] = UniformDraw(rng, lower_[i], upper_[i]);
    seed.tail<kDof - kArmDof>().setConstant(travel);
    const PoseResult grasp = SolvePose(T_world_grasp, seed);
    if (!grasp.converged) {
      ++unconverged;
      continue;
    }
    if (const std::string hit = CollisionAt(grasp.q); !hit.empty()) {
      grasp_collision = "collision at the grasp: " + hit;
      continue;
    }
    PoseResult standoff;
    if (!SolveStandoff(T_world_standoff, grasp.q, seed_key + s, &standoff, &standoff_failure)) continue;
    out.reachable = true;
    out.q_grasp = grasp.q;
    out.q_standoff = standoff.q;
    out.position_error_m = std::max(grasp.error.position_m, standoff.error.position_m);
    out.orientation_error_rad = std::max(grasp.error.orientation_rad, standoff.error.orientation_rad);
    return out;
  }
  out.failure = !standoff_failure.empty() ? standoff_failure
              : !grasp_collision.empty() ? grasp_collision
                                         : "no grasp IK solution within tolerances from " + std::to_string(unconverged) + " seeds";
  return out;
}

}  // namespace switchopt
