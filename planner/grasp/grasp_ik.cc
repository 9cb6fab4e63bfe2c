#include "planner/grasp/grasp_ik.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "sim/seeded_stream.h"

namespace switchopt {

std::string IkOptions::Validate() const {
  if (const std::string why = PoseIkOptions::Validate(); !why.empty()) return why;
  if (seeds < 1) return "seeds must be >= 1";
  if (standoff_seeds < 1) return "standoff_seeds must be >= 1";
  if (!(standoff_perturbation >= 0 && standoff_perturbation < 3.2)) return "standoff_perturbation must be in [0, 3.2)";
  if (!(max_standoff_distance > 0 && std::isfinite(max_standoff_distance))) return "max_standoff_distance must be > 0";
  return "";
}

GraspIk::GraspIk(const World& world, const CollisionMargins& margins, const std::string& target_object,
                   const IkOptions& options)
    : world_(world), options_(options), pose_(world, options), kin_(world), collisions_(world, margins, target_object),
      site_(world.FrameSite(world.grasp_frame())), lower_(world.lower_limits()), upper_(world.upper_limits()) {
  if (const std::string why = options.Validate(); !why.empty()) throw std::invalid_argument("IK options: " + why);
  if (const std::string why = margins.Validate(); !why.empty()) throw std::invalid_argument("collision margins: " + why);
  // Reach bound: body origins lie on their joints' axes (URDF: joint frame = child frame), so the distance
  // between consecutive origins along the chain never changes; their sum from the shoulder bounds the reach
  // of the wrist centre: the origin of the lowest body with a joint, rigidly attached to the grasping frame.
  const mjModel* m = world.model();
  const std::string& shoulder_link = world.group().shoulder_link;
  const int shoulder = mj_name2id(m, mjOBJ_BODY, shoulder_link.c_str());
  if (shoulder < 0) throw std::runtime_error("robot model has no body " + shoulder_link);
  const mjData* d = kin_.data();
  int b = m->site_bodyid[site_];
  for (; m->body_jntnum[b] == 0; b = m->body_parentid[b])
    if (b == shoulder || b <= 0) throw std::runtime_error(world.grasp_frame() + " has no joint below " + shoulder_link);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_site(d->site_xmat + 9 * site_);
  wrist_in_frame_ = R_site.transpose() * (Eigen::Vector3d(d->xpos + 3 * b) - Eigen::Vector3d(d->site_xpos + 3 * site_));
  for (; b != shoulder; b = m->body_parentid[b]) {
    if (b <= 0) throw std::runtime_error(world.grasp_frame() + " is not below " + shoulder_link);
    reach_m_ += (Eigen::Vector3d(d->xpos + 3 * b) - Eigen::Vector3d(d->xpos + 3 * m->body_parentid[b])).norm();
  }
  // A solution meets its target within the tolerances: the wrist centre moves by at most the position
  // tolerance plus the chord the orientation tolerance sweeps at the wrist's distance from the frame.
  reach_slack_m_ = options.position_tolerance_m + wrist_in_frame_.norm() * options.orientation_tolerance_rad + 1e-6;
  JointVector q = world.start_configuration();
  q[0] = lower_[0];
  kin_.SetConfiguration(q);
  shoulder_low_ = Eigen::Vector3d(d->xpos + 3 * shoulder);
  q[0] = upper_[0];
  kin_.SetConfiguration(q);
  shoulder_high_ = Eigen::Vector3d(d->xpos + 3 * shoulder);
}

bool GraspIk::OutOfReach(const Pose& T_world_frame) const {
  const Eigen::Vector3d p = T_world_frame.position + T_world_frame.rotation * wrist_in_frame_;
  const Eigen::Vector3d s = shoulder_high_ - shoulder_low_;
  const double t = s.squaredNorm() > 0 ? std::clamp((p - shoulder_low_).dot(s) / s.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (shoulder_low_ + t * s)).norm() > reach_m_ + reach_slack_m_;
}

std::string GraspIk::CollisionAt(const JointVector& q) {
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

bool GraspIk::SolveStandoff(const Pose& T_world_standoff, const JointVector& q_grasp, uint64_t seed_key,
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

IkSolution GraspIk::SolveGrasp(const Pose& T_world_grasp, const Pose& T_world_standoff, double opening_m,
                                uint64_t seed_key) {
  IkSolution out;
  if (OutOfReach(T_world_grasp) || OutOfReach(T_world_standoff)) {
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
