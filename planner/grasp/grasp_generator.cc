#include "planner/grasp/grasp_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <stdexcept>

#include "models/angles.h"
#include "models/planning_group.h"
#include "models/pose_math.h"
#include "planner/grasp/gripper_model.h"
#include "planner/grasp/scene_solids.h"
#include "sim/line_interval.h"
#include "sim/primitive_distance.h"
#include "sim/prism_extent.h"
#include "sim/seeded_stream.h"

namespace switchopt {
namespace {

// The generator's draws (sim/seeded_stream.h: the same stream on every standard library).
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  double Uniform(double lo, double hi) { return UniformDraw(engine_, lo, hi); }
  double Sign() { return (engine_() >> 63) ? 1.0 : -1.0; }

 private:
  std::mt19937_64 engine_;
};

// A way of closing the fingers on one part: across a box face pair, a diameter, or a short cylinder's axis.
struct Family {
  enum class Kind { kFaceNormal, kDiameter, kAxial };
  const ConvexSolid* part = nullptr;
  Kind kind = Kind::kFaceNormal;
  int axis = 2;  // kFaceNormal: the box axis closed across
};

// A contact midpoint m on the part's mid-plane and the closing axis y (world frame).
struct Contact {
  Eigen::Vector3d m, y;
};

struct Candidate {
  Pose T_world_grasp;
  double opening_m = 0.0;
};

std::vector<Family> GraspFamilies(const std::vector<const ConvexSolid*>& parts, double max_width_m) {
  std::vector<Family> out;
  for (const ConvexSolid* p : parts) {
    switch (p->type) {
      case ConvexSolid::Type::kBox:
        for (int k = 0; k < 3; ++k)
          if (2 * p->half[k] <= max_width_m) out.push_back({p, Family::Kind::kFaceNormal, k});
        break;
      case ConvexSolid::Type::kCylinder:
        if (2 * p->half.x() <= max_width_m) out.push_back({p, Family::Kind::kDiameter, 2});
        if (2 * p->half.z() <= max_width_m) out.push_back({p, Family::Kind::kAxial, 2});
        break;
      case ConvexSolid::Type::kCapsule:
      case ConvexSolid::Type::kSphere:
        if (2 * p->half.x() <= max_width_m) out.push_back({p, Family::Kind::kDiameter, 2});
        break;
      case ConvexSolid::Type::kHalfSpace:
        break;
    }
  }
  return out;
}

Eigen::Vector3d UnitAround(const Eigen::Vector3d& u, const Eigen::Vector3d& v, double angle) {
  return std::cos(angle) * u + std::sin(angle) * v;
}

Contact SampleContact(const Family& f, Rng& rng) {
  const ConvexSolid& s = *f.part;
  const Eigen::Vector3d c0 = s.R.col(0), c1 = s.R.col(1), c2 = s.R.col(2);
  Contact out;
  switch (f.kind) {
    case Family::Kind::kFaceNormal: {
      Eigen::Vector3d local(rng.Uniform(-1, 1) * s.half.x(), rng.Uniform(-1, 1) * s.half.y(),
                            rng.Uniform(-1, 1) * s.half.z());
      local[f.axis] = 0.0;  // on the mid-plane between the two gripped faces
      out.m = s.center + s.R * local;
      out.y = rng.Sign() * s.R.col(f.axis);
      break;
    }
    case Family::Kind::kDiameter:  // m on the axis, so the closing line is a full diameter
      out.m = s.type == ConvexSolid::Type::kSphere ? s.center : s.center + rng.Uniform(-1, 1) * s.half.z() * c2;
      out.y = UnitAround(c0, c1, rng.Uniform(0, 2 * kPi));
      if (s.type == ConvexSolid::Type::kSphere) out.y = UnitAround(out.y, c2, rng.Uniform(0, kPi));
      break;
    case Family::Kind::kAxial: {  // m anywhere on the middle disc, closing along the axis
      const double r = s.half.x() * std::sqrt(rng.Uniform(0, 1));
      out.m = s.center + r * UnitAround(c0, c1, rng.Uniform(0, 2 * kPi));
      out.y = rng.Sign() * c2;
      break;
    }
  }
  return out;
}

Eigen::Vector3d AnyPerpendicular(const Eigen::Vector3d& y) {
  const Eigen::Vector3d helper = std::abs(y.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  return y.cross(helper).normalized();
}

// The acceptance rules of grasp_generator.h, in the order GraspFilter checks them.
enum class Rule { kWidth, kDepth, kAntipodal, kBetweenPads, kGraspCollision, kStandoffCollision, kNotHoldable, kCount };

// How many candidates each rule rejected, for the message when none is accepted.
class RejectionTally {
 public:
  void Count(Rule rule) { ++rejected_[static_cast<int>(rule)]; }
  // The rules are checked in the order of Rule, so the last rule that rejected anything is where the
  // candidates that came furthest failed: that is the reason to name (the early, geometric rules reject
  // most samples of any object).
  std::string Summary() const {
    static const char* names[] = {"closing width exceeds the opening",
                                  "no depth keeps the pads on it and the gripper above the table",
                                  "not a stable parallel-jaw contact", "another body between the pads",
                                  "open gripper collides at the grasp", "closed gripper collides at the standoff",
                                  "the pads' friction cannot carry the object's weight or its twist about the closing axis"};
    int furthest = 0;
    for (int r = 1; r < static_cast<int>(Rule::kCount); ++r)
      if (rejected_[r] > 0) furthest = r;
    return std::string(names[furthest]) + " (" + std::to_string(rejected_[furthest]) + " of " + std::to_string(Total()) +
           " candidates got that far)";
  }
  int Total() const {
    int n = 0;
    for (int r : rejected_) n += r;
    return n;
  }

 private:
  std::vector<int> rejected_ = std::vector<int>(static_cast<int>(Rule::kCount), 0);
};

// Applies the acceptance rules to one (contact, approach) pair.
class GraspFilter {
 public:
  // The right gripper's model whichever arm the World plans with: the grippers are identical, but their
  // capsules computed through the left arm's chain differ by rounding (~1e-16 m), and a set must not
  // depend on the arm that generated it (a dual-arm trial generates one set for both arms).
  GraspFilter(const World& world, int target_body, const GraspGeneratorOptions& o)
      : gripper_(world.robot(), RightArm()),
        closed_(gripper_.Capsules(0.0)),
        solids_(SceneSolids(world)),
        target_body_(target_body),
        o_(o),
        table_height_(world.table_height_m()), min_height_(table_height_ + o.min_height_above_table_m) {
    for (const SceneSolid& s : solids_)
      if (s.body == target_body_) parts_.push_back(&s);
    MjDataPtr d = world.NewData();
    mj_kinematics(world.model(), d.get());
    centre_of_mass_ = Eigen::Vector3d(d->xipos + 3 * target_body_);
    weight_n_ = world.model()->body_mass[target_body_] * -world.model()->opt.gravity[2];
  }
  const std::vector<const ConvexSolid*>& parts() const { return parts_; }
  const GripperModel& gripper() const { return gripper_; }

  // The candidate in *out, or the rule that rejected it.
  std::optional<Rule> Evaluate(const Family& f, const Contact& c, const Eigen::Vector3d& x, Rng& rng,
                               Candidate* out) const {
    double a0, a1;
    if (!LineInterval(*f.part, c.m, c.y, &a0, &a1)) return Rule::kWidth;
    double width = a1 - a0;
    out->opening_m = Opening(width);
    if (out->opening_m > o_.max_opening_m) return Rule::kWidth;
    const Eigen::Vector3d m = c.m + 0.5 * (a0 + a1) * c.y;  // centred between the contacts
    Eigen::Matrix3d R;
    R << x, c.y, x.cross(c.y);
    std::vector<Capsule> capsules = gripper_.Capsules(0.5 * out->opening_m);
    double lo, hi;
    if (!DepthRange(*f.part, m, R, capsules, &lo, &hi)) return Rule::kDepth;
    const double xc = rng.Uniform(lo, hi);
    out->T_world_grasp = MakePose(m - xc * x, R);
    double shift = 0.0;
    if (!Supported(out->T_world_grasp, width, out->opening_m, &shift)) return Rule::kAntipodal;
    if (shift != 0.0) {  // a finger rests on two supports beyond the contact line: re-centre and widen
      width += std::abs(shift);
      out->opening_m = Opening(width);
      if (out->opening_m > o_.max_opening_m) return Rule::kWidth;
      out->T_world_grasp.position += 0.5 * shift * c.y;
      capsules = gripper_.Capsules(0.5 * out->opening_m);
    }
    if (!NothingBetweenPads(out->T_world_grasp, out->opening_m)) return Rule::kBetweenPads;
    if (!GripperClear(out->T_world_grasp, capsules)) return Rule::kGraspCollision;
    if (!GripperClear(StandoffPose(out->T_world_grasp, o_.standoff_m), closed_)) return Rule::kStandoffCollision;
    if (!Holdable(out->T_world_grasp, width)) return Rule::kNotHoldable;
    return std::nullopt;
  }

 private:
  // The depths xc of the contact midpoint m along the approach (grasp origin = m - xc x) that keep m within
  // the pads, the palm face target_margin_m behind the part along the approach line, the grasp origin
  // min_height_above_table_m above the table, and every gripper capsule obstacle_margin_m above the table
  // plane. All are linear in xc, so the feasible set is an interval; sampling inside it (rather than
  // rejecting afterwards) keeps low, flat objects from starving the pool.
  // The preferred window is mid-pad (contact_depth_m +- contact_depth_tolerance_m); when no depth in it is
  // feasible the contact may move toward the pads' ends, up to pinch_min_bite_m inside them: the fingertip
  // pinch of an object too low for mid-pad contact (the fingertips then stop just above the table).
  bool DepthRange(const ConvexSolid& part, const Eigen::Vector3d& m, const Eigen::Matrix3d& R,
                  const std::vector<Capsule>& capsules, double* lo, double* hi) const {
    if (DepthRangeIn(part, m, R, capsules, o_.contact_depth_m - o_.contact_depth_tolerance_m,
                     o_.contact_depth_m + o_.contact_depth_tolerance_m, lo, hi))
      return true;
    return DepthRangeIn(part, m, R, capsules, gripper_.pad_x_min() + o_.pinch_min_bite_m,
                        gripper_.pad_x_max() - o_.pinch_min_bite_m, lo, hi);
  }

  bool DepthRangeIn(const ConvexSolid& part, const Eigen::Vector3d& m, const Eigen::Matrix3d& R,
                    const std::vector<Capsule>& capsules, double window_lo, double window_hi, double* lo,
                    double* hi) const {
    const Eigen::Vector3d x = R.col(0);
    *lo = window_lo;
    *hi = window_hi;
    double b0, b1;
    if (LineInterval(part, m, -x, &b0, &b1) && b1 > 0) *lo = std::max(*lo, b1 + o_.target_margin_m + gripper_.palm_face_x());
    // Height of a grasp-frame point p at depth xc: m.z + (R (p - xc e_x)).z = z0 - xc x.z, needed >= floor.
    auto above = [&](const Eigen::Vector3d& p, double floor) {
      const double z0 = m.z() + (R * p).z();
      if (x.z() < -1e-12) *lo = std::max(*lo, (floor - z0) / -x.z());
      else if (x.z() > 1e-12) *hi = std::min(*hi, (z0 - floor) / x.z());
      else if (z0 < floor) *hi = -1e9;
    };
    above(Eigen::Vector3d::Zero(), min_height_);
    for (const Capsule& cap : capsules)
      for (const Eigen::Vector3d& p : {cap.a, cap.b}) above(p, table_height_ + o_.obstacle_margin_m + cap.radius_m);
    return *lo <= *hi;
  }

  // Whether the closing pads hold the object stably (parallel plates stop at the object's outermost points
  // within the pads). Antipodal: no part reaches further toward a finger than the contact line does (within
  // antipodal_tolerance_m). The one exception is a finger inside a concave arrangement of parts (a pad inside
  // a bowl's wall ring): other parts may reach beyond the contact line toward ONE finger, provided parts on
  // both sides of the contact along the pad width do, so that finger rests on two supports straddling the
  // other finger's contact. Then *shift is the signed reach (grasp-frame y) by which the fingers must open
  // further on that side.
  bool Supported(const Pose& T, double width, double opening, double* shift) const {
    const double pad_mid_z = 0.5 * (gripper_.pad_z_min() + gripper_.pad_z_max());
    const double central = 0.25 * (gripper_.pad_z_max() - gripper_.pad_z_min());  // "straddling" means beyond this
    double reach[2] = {0, 0};       // beyond the contact line, toward the -y and the +y finger
    bool below[2] = {false, false}, above[2] = {false, false};
    const Pose T_grasp_world = Inverse(T);
    for (const ConvexSolid* p : parts_) {
      double y0, y1;
      if (!PrismExtent(*p, T, gripper_.pad_x_min(), gripper_.pad_x_max(), gripper_.pad_z_min(), gripper_.pad_z_max(),
                       o_.ray_spacing_m, &y0, &y1))
        continue;
      if (y1 < -0.5 * opening || y0 > 0.5 * opening) continue;  // beyond a finger: the capsule test's business
      const double z = Apply(T_grasp_world, p->center).z() - pad_mid_z;
      const double excess[2] = {-0.5 * width - y0, y1 - 0.5 * width};
      for (int side = 0; side < 2; ++side) {
        if (excess[side] <= o_.antipodal_tolerance_m) continue;
        if (std::abs(z) < central) return false;  // the contact line is not where the object is widest
        reach[side] = std::max(reach[side], excess[side]);
        (z < 0 ? below : above)[side] = true;
      }
    }
    if (reach[0] > 0 && reach[1] > 0) return false;
    for (int side = 0; side < 2; ++side)
      if (reach[side] > 0 && !(below[side] && above[side])) return false;
    *shift = reach[1] > 0 ? reach[1] : -reach[0];
    return true;
  }

  // Whether friction at the pads can carry the object once lifted (Coulomb, squeeze_force_n per pad, pressure
  // spread evenly over each pad's contact patch): the weight needs 2 mu F >= m g, and gravity's torque about
  // the closing axis through the patches (a bottle held near its cap swings down about that axis) needs
  // sum over pads of mu F r_f >= |((c - p) x m g) . y|, r_f the mean distance of the pad's patch points from
  // their centroid (a uniformly pressed patch resists twisting with mu F times that mean lever), never below
  // pad_min_patch_radius_m (a rubber pad flattens into a patch of a few mm even on a curved surface).
  // Torques about the other two axes are carried by the normal forces across the pad and are not limiting.
  // The patch: grasp-frame lines along y over the pad rectangle, spaced patch_spacing_m, whose chord
  // through the object ends within antipodal_tolerance_m of a contact plane (y = +-width / 2).
  bool Holdable(const Pose& T, double width) const {
    const double mu_f = o_.pad_friction * o_.squeeze_force_n;
    if (2 * mu_f < weight_n_) return false;
    double lever_sum = 0.0;
    Eigen::Vector3d centroid_sum = Eigen::Vector3d::Zero();
    int patches = 0;
    for (int side = 0; side < 2; ++side) {
      std::vector<Eigen::Vector2d> patch = PatchPoints(T, width, side);
      if (patch.empty()) continue;
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for (const auto& q : patch) c += q / patch.size();
      double mean = 0.0;
      for (const auto& q : patch) mean += (q - c).norm() / patch.size();
      lever_sum += std::max(mean, o_.pad_min_patch_radius_m);
      centroid_sum += Apply(T, Eigen::Vector3d(c.x(), 0.0, c.y()));
      ++patches;
    }
    if (patches == 0) return false;
    const Eigen::Vector3d p = centroid_sum / patches, y = T.rotation * Eigen::Vector3d::UnitY();
    const double gravity_torque = std::abs((centre_of_mass_ - p).cross(Eigen::Vector3d(0, 0, -weight_n_)).dot(y));
    return gravity_torque <= mu_f * lever_sum;
  }

  // (x, z) grasp-frame points of the pad rectangle where the object touches pad `side` (0: -y, 1: +y).
  std::vector<Eigen::Vector2d> PatchPoints(const Pose& T, double width, int side) const {
    std::vector<Eigen::Vector2d> out;
    const Eigen::Vector3d y = T.rotation * Eigen::Vector3d::UnitY();
    const int nx = std::max(1, static_cast<int>(std::ceil((gripper_.pad_x_max() - gripper_.pad_x_min()) / o_.patch_spacing_m)));
    const int nz = std::max(1, static_cast<int>(std::ceil((gripper_.pad_z_max() - gripper_.pad_z_min()) / o_.patch_spacing_m)));
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < nz; ++k) {
        const double x = gripper_.pad_x_min() + (i + 0.5) * (gripper_.pad_x_max() - gripper_.pad_x_min()) / nx;
        const double z = gripper_.pad_z_min() + (k + 0.5) * (gripper_.pad_z_max() - gripper_.pad_z_min()) / nz;
        const Eigen::Vector3d o = Apply(T, Eigen::Vector3d(x, 0.0, z));
        for (const ConvexSolid* part : parts_) {
          double t0, t1;
          if (!LineInterval(*part, o, y, &t0, &t1)) continue;
          const double reach = side == 0 ? -t0 : t1;  // how far toward that pad the object extends
          if (reach >= 0.5 * width - o_.antipodal_tolerance_m) {
            out.emplace_back(x, z);
            break;
          }
        }
      }
    return out;
  }

  // Opening for a closing width: width + 2 x clearance_m, or for a tight fit whatever the gripper has left,
  // as long as min_clearance_m per side remains (the tuna can: 0.0856 in 0.09).
  double Opening(double width) const {
    const double preferred = width + 2 * o_.clearance_m;
    if (preferred <= o_.max_opening_m) return preferred;
    return width + 2 * o_.min_clearance_m <= o_.max_opening_m ? o_.max_opening_m : preferred;
  }

  // No table or other object inside the box swept by the closing pads.
  bool NothingBetweenPads(const Pose& T, double opening) const {
    const double hx = 0.5 * (gripper_.pad_x_max() - gripper_.pad_x_min());
    const double hz = 0.5 * (gripper_.pad_z_max() - gripper_.pad_z_min());
    const Eigen::Vector3d centre =
        Apply(T, Eigen::Vector3d(gripper_.pad_x_min() + hx, 0, gripper_.pad_z_min() + hz));
    const double radius = Eigen::Vector3d(hx, 0.5 * opening, hz).norm();
    for (const SceneSolid& s : solids_) {
      if (s.body == target_body_ || (s.center - centre).norm() > radius + s.bound_radius) continue;
      double y0, y1;
      if (PrismExtent(s, T, gripper_.pad_x_min(), gripper_.pad_x_max(), gripper_.pad_z_min(), gripper_.pad_z_max(),
                      o_.ray_spacing_m, &y0, &y1) &&
          y1 > -0.5 * opening && y0 < 0.5 * opening)
        return false;
    }
    return true;
  }

  bool GripperClear(const Pose& T, const std::vector<Capsule>& capsules) const {
    for (const Capsule& cap : capsules) {
      const Eigen::Vector3d a = Apply(T, cap.a), b = Apply(T, cap.b);
      const double half_len = 0.5 * (b - a).norm();
      for (const SceneSolid& s : solids_) {
        const double need = cap.radius_m + (s.body == target_body_ ? o_.target_margin_m : o_.obstacle_margin_m);
        if ((s.center - 0.5 * (a + b)).norm() > half_len + need + s.bound_radius) continue;
        if (SegmentSignedDistance(s, a, b, need).distance_m < need) return false;
      }
    }
    return true;
  }

  GripperModel gripper_;
  std::vector<Capsule> closed_;  // fingers closed, as at the standoff
  std::vector<SceneSolid> solids_;
  std::vector<const ConvexSolid*> parts_;
  int target_body_;
  Eigen::Vector3d centre_of_mass_ = Eigen::Vector3d::Zero();  // world frame, resting pose
  double weight_n_ = 0.0;
  GraspGeneratorOptions o_;
  double table_height_, min_height_;
};

std::vector<Candidate> SamplePool(const GraspFilter& eval, const std::vector<Family>& families,
                                  const GraspGeneratorOptions& o, RejectionTally* tally) {
  std::vector<Candidate> pool;
  if (families.empty()) return pool;
  Rng rng(o.seed);
  const int target = std::max(o.pool, o.count);
  for (int sample = 0; sample < o.max_contact_samples && static_cast<int>(pool.size()) < target; ++sample) {
    const Family& f = families[sample % families.size()];  // round-robin: every graspable part gets samples
    const Contact c = SampleContact(f, rng);
    const Eigen::Vector3d e1 = AnyPerpendicular(c.y), e2 = c.y.cross(e1);
    const double theta0 = rng.Uniform(0, 2 * kPi / o.rolls);
    for (int j = 0; j < o.rolls && static_cast<int>(pool.size()) < target; ++j) {
      Candidate cand;
      if (const std::optional<Rule> rejected = eval.Evaluate(f, c, UnitAround(e1, e2, theta0 + 2 * kPi * j / o.rolls), rng, &cand))
        tally->Count(*rejected);
      else
        pool.push_back(cand);
    }
  }
  return pool;
}

// Greedy farthest-point order starting from pool[0]; ties go to the lowest index (deterministic).
std::vector<int> FarthestPointSubset(const std::vector<Candidate>& pool, int count, double rotation_weight) {
  std::vector<int> chosen;
  if (pool.empty()) return chosen;
  auto dist = [&](int i, int j) {
    return (pool[i].T_world_grasp.position - pool[j].T_world_grasp.position).norm() +
           rotation_weight * AngleBetween(pool[i].T_world_grasp.rotation, pool[j].T_world_grasp.rotation);
  };
  std::vector<double> nearest(pool.size(), std::numeric_limits<double>::infinity());
  int next = 0;
  while (static_cast<int>(chosen.size()) < std::min<int>(count, pool.size())) {
    chosen.push_back(next);
    int best = -1;
    for (int i = 0; i < static_cast<int>(pool.size()); ++i) {
      nearest[i] = std::min(nearest[i], dist(next, i));
      if (best < 0 || nearest[i] > nearest[best]) best = i;
    }
    next = best;
  }
  return chosen;
}

}  // namespace

Pose RestingObjectPose(const World& world, int body) {
  MjDataPtr d = world.NewData();
  mj_kinematics(world.model(), d.get());
  const double* q = d->xquat + 4 * body;
  return MakePose(Eigen::Vector3d(d->xpos + 3 * body), Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
}

std::string GraspGeneratorOptions::Validate() const {
  if (count < 1) return "count must be >= 1";
  if (pool < 1) return "pool must be >= 1";
  if (max_contact_samples < 1) return "max_contact_samples must be >= 1";
  if (rolls < 1) return "rolls must be >= 1";
  if (const std::string e = ValidateStandoff(standoff_m); !e.empty()) return e;
  for (double v : {clearance_m, min_clearance_m, pinch_min_bite_m, max_opening_m, contact_depth_m, contact_depth_tolerance_m, min_height_above_table_m,
                   target_margin_m, obstacle_margin_m, antipodal_tolerance_m, rotation_weight_m_per_rad, ray_spacing_m})
    if (!std::isfinite(v)) return "grasp generator options must be finite";
  if (clearance_m < 0 || clearance_m > 0.02) return "clearance_m must be in [0, 0.02]";
  if (!(min_clearance_m >= 0 && min_clearance_m <= clearance_m)) return "min_clearance_m must be in [0, clearance_m]";
  if (!(pinch_min_bite_m >= 0 && pinch_min_bite_m < 0.05)) return "pinch_min_bite_m must be in [0, 0.05)";
  if (max_opening_m <= 2 * clearance_m) return "max_opening_m must exceed 2 x clearance_m";
  if (contact_depth_tolerance_m < 0) return "contact_depth_tolerance_m must be >= 0";
  if (target_margin_m < 0 || obstacle_margin_m < 0 || antipodal_tolerance_m < 0) return "margins must be >= 0";
  if (rotation_weight_m_per_rad < 0) return "rotation_weight_m_per_rad must be >= 0";
  if (!(pad_friction > 0 && pad_friction <= 5)) return "pad_friction must be in (0, 5]";
  if (!(squeeze_force_n > 0 && squeeze_force_n <= 100)) return "squeeze_force_n must be in (0, 100] N";
  if (!(pad_min_patch_radius_m >= 0 && pad_min_patch_radius_m <= 0.05)) return "pad_min_patch_radius_m must be in [0, 0.05]";
  if (!(patch_spacing_m >= 1e-3 && patch_spacing_m <= 0.02)) return "patch_spacing_m must be in [0.001, 0.02]";
  if (ray_spacing_m < 1e-4 || ray_spacing_m > 0.02) return "ray_spacing_m must be in [1e-4, 0.02]";
  return "";
}

GraspSet GenerateGrasps(const World& world, const std::string& object, const GraspGeneratorOptions& o,
                        std::string* why_none) {
  if (const std::string why = o.Validate(); !why.empty()) throw std::invalid_argument("grasp generator: " + why);
  const int body = world.ObjectBody(object);
  const GraspFilter eval(world, body, o);
  const GripperModel& gripper = eval.gripper();
  if (o.max_opening_m > gripper.max_opening_m() + 1e-12)
    throw std::invalid_argument("grasp generator: max_opening_m exceeds the gripper's opening");
  if (o.contact_depth_m - o.contact_depth_tolerance_m < gripper.pad_x_min() ||
      o.contact_depth_m + o.contact_depth_tolerance_m > gripper.pad_x_max())
    throw std::invalid_argument("grasp generator: contact depth range leaves the finger pads");

  const std::vector<Family> families = GraspFamilies(eval.parts(), o.max_opening_m - 2 * o.min_clearance_m);
  RejectionTally tally;
  const std::vector<Candidate> pool = SamplePool(eval, families, o, &tally);
  if (why_none && pool.empty()) {
    char opening[64];
    std::snprintf(opening, sizeof opening, "%.3f", o.max_opening_m);
    *why_none = families.empty() ? "every closing width of its parts exceeds the " + std::string(opening) +
                                       " m opening (less 2 x the minimum clearance)"
                                 : "no holdable grasp: the candidates that came furthest failed because: " +
                                       tally.Summary();
  }
  GraspSet set;
  set.object = object;
  set.standoff_m = o.standoff_m;
  set.T_world_object = RestingObjectPose(world, body);
  const Pose T_object_world = Inverse(set.T_world_object);
  for (int i : FarthestPointSubset(pool, o.count, o.rotation_weight_m_per_rad)) {
    GraspCandidate g;
    g.index = static_cast<int>(set.grasps.size());
    g.T_object_grasp = Compose(T_object_world, pool[i].T_world_grasp);
    g.opening_m = pool[i].opening_m;
    set.grasps.push_back(g);
  }
  return set;
}

}  // namespace switchopt
