#include "sim/grasp_run.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include "models/pose_math.h"
#include "sim/collision_query.h"
#include "sim/pose_ik.h"

namespace switchopt {
namespace {

// Cartesian tracking error needs two FK evaluations; every 5 steps (10 ms at the default timestep)
// resolves the error's time course well and keeps the cost off the physics loop.
constexpr int kCartesianErrorEverySteps = 5;
constexpr int kMoveIkIterations = 5;  // pose IK steps per Cartesian waypoint (each a 1 cm move by default)

// The clearances a Cartesian move must keep, as rows to stack under its pose IK steps: for each robot pair
// nearer than its margin, other than the gripper against the held object, d(q + dq) ~ d + g dq should reach
// the margin, so the step slides the elbow away from the head rather than into it.
StackedRows ViolatedClearances(const CollisionQuery& query, const Kinematics& kin) {
  std::vector<ContactPair> pairs = query.Query(kin, true);
  std::vector<int> keep;
  for (int i = 0; i < static_cast<int>(pairs.size()); ++i)
    if (pairs[i].violation_m() > 0 && (pairs[i].self || kin.world().model()->geom_bodyid[pairs[i].geom_b] != query.target_body()))
      keep.push_back(i);
  StackedRows c;
  c.G.resize(keep.size(), kArmDof);
  c.target.resize(keep.size());
  for (int r = 0; r < static_cast<int>(keep.size()); ++r) {
    c.G.row(r) = pairs[keep[r]].gradient.leftCols<kArmDof>();
    c.target[r] = pairs[keep[r]].violation_m();  // margin - distance (m), > 0
  }
  return c;
}

}  // namespace

Reference PathReference(const TimedPath& path) {
  return [&path](double t, JointVector* q, JointVector* qd) { path.Sample(t, q, qd); };
}

Reference FingerRampReference(const JointVector& q_open, double finger_q, double ramp_s) {
  return [q_open, finger_q, ramp_s](double t, JointVector* q, JointVector* qd) {
    const double u = std::min(1.0, t / ramp_s);
    *q = q_open;
    for (int i = kFingerIndex0; i < kDof; ++i) (*q)[i] = q_open[i] + u * (finger_q - q_open[i]);
    qd->setZero();
  };
}

Reference HoldReference(const JointVector& q_hold) {
  return [q_hold](double, JointVector* q, JointVector* qd) {
    *q = q_hold;
    qd->setZero();
  };
}

std::vector<JointVector> CartesianWaypoints(const World& world, const std::string& target, const JointVector& q0,
                                            const Eigen::Vector3d& delta_m, int steps,
                                            const Eigen::AngleAxisd& turn_world) {
  Kinematics kin(world);  // full model: the clearances
  PoseIk ik(world);
  const CollisionQuery query(world, CollisionMargins{}, target);
  kin.SetConfiguration(q0);
  const Pose T0 = kin.FramePose(world.FrameSite(world.grasp_frame()));
  std::vector<JointVector> path = {q0};
  JointVector q = q0;
  const double torso_top = world.upper_limits()[kTorsoIndex];
  const double rise = std::max(0.0, delta_m.z());
  for (int k = 1; k <= steps; ++k) {
    // (d k) / steps, not d (k / steps): the same rounding as the lift always had.
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(turn_world.angle() * k / steps, turn_world.axis()));
    const Pose T = MakePose(T0.position + delta_m * static_cast<double>(k) / steps, turn * T0.rotation);
    if (rise > 0) q[kTorsoIndex] = std::min(q0[kTorsoIndex] + rise * k / steps, torso_top);
    for (int it = 0; it < kMoveIkIterations; ++it) {
      kin.SetConfiguration(q);
      q = ik.Step(q, T, ViolatedClearances(query, kin));
    }
    q.tail<kDof - kArmDof>() = q0.tail<kDof - kArmDof>();  // fingers keep squeezing
    path.push_back(q);
  }
  return path;
}

void OpenFingersAhead(std::vector<JointVector>* path) {
  JointVector widest = path->front();
  for (const JointVector& q : *path)
    for (int i = kFingerIndex0; i < kDof; ++i) widest[i] = std::max(widest[i], q[i]);
  for (JointVector& q : *path) q.tail<kDof - kFingerIndex0>() = widest.tail<kDof - kFingerIndex0>();
}

namespace {

// Per geom pair that CollisionQuery lists, the smallest distance (m; < 0 penetration) over `path` sampled at
// kSweepSamples points per segment (linear in the joints, as TimedPath moves), and the pair's safety margin.
constexpr int kSweepSamples = 10;  // ~2 mm of grasping-frame travel per sample on a 2 cm final-approach segment
struct PairClearance {
  double least_m;
  double margin_m;
};
std::map<std::pair<int, int>, PairClearance> SweepClearances(Kinematics& kin, const CollisionQuery& query,
                                                             const std::vector<JointVector>& path) {
  std::map<std::pair<int, int>, PairClearance> least;
  for (size_t k = 0; k + 1 < path.size(); ++k)
    for (int i = 0; i <= kSweepSamples; ++i) {
      kin.SetConfiguration(path[k] + (path[k + 1] - path[k]) * (static_cast<double>(i) / kSweepSamples));
      for (const ContactPair& p : query.Query(kin, false)) {
        auto [it, inserted] = least.emplace(std::make_pair(p.geom_a, p.geom_b), PairClearance{p.distance_m, p.safety_margin_m});
        if (!inserted) it->second.least_m = std::min(it->second.least_m, p.distance_m);
      }
    }
  return least;
}

}  // namespace

bool OpeningAheadRepairsThePlan(const World& world, const std::string& target, const std::vector<JointVector>& plan,
                                const std::vector<JointVector>& changed) {
  Kinematics kin(world);
  const CollisionQuery query(world, CollisionMargins{}, target);
  const auto planned = SweepClearances(kin, query, plan);
  bool plan_penetrates = false;
  for (const auto& [pair, c] : planned) plan_penetrates |= c.least_m < 0;
  if (!plan_penetrates) return false;  // what the plan does is clear between its waypoints too: keep it
  for (const auto& [pair, c] : SweepClearances(kin, query, changed)) {
    if (c.least_m >= c.margin_m) continue;  // clear by the planner's own margin for that pair
    const auto it = planned.find(pair);
    if (it == planned.end() || c.least_m < it->second.least_m) return false;
  }
  return true;
}

int FinalApproachStart(const World& world, const std::vector<JointVector>& path, double distance_m) {
  if (path.empty()) throw std::invalid_argument("FinalApproachStart: empty path");
  const int last = static_cast<int>(path.size()) - 1;
  if (distance_m <= 0) return last;
  Kinematics kin(world);
  const int site = world.FrameSite(world.grasp_frame());
  kin.SetConfiguration(path[last]);
  const Eigen::Vector3d goal = kin.FramePose(site).position;
  int start = last;
  while (start > 0) {
    kin.SetConfiguration(path[start - 1]);
    if ((kin.FramePose(site).position - goal).norm() > distance_m) break;
    --start;
  }
  return start;
}

GraspRun::GraspRun(const World& world, const std::string& target, const ExecutionOptions& options)
    : world_(world),
      options_(options),
      session_(world, options.timestep_s, options.gravity_compensation),
      kin_(world),
      target_(target),
      site_(world.FrameSite(world.grasp_frame())),
      target_body_(world.ObjectBody(target)) {
  session_.SetFingerForceLimit(options.close_force_n, options.close_overtravel_m);
  if (options.sparse_jacobian) session_.UseSparseJacobian();
  if (options.max_contact_depth_m > 0) session_.SetMaxContactDepth(options.max_contact_depth_m);
  session_.SetFrictionImpedanceRatio(options.friction_impratio);
  if (options.contact_timeconst_steps > 0) session_.SetContactTimeConstant(options.contact_timeconst_steps * options.timestep_s);
  for (int f = 0; f < 2; ++f) finger_body_[f] = mj_name2id(world.model(), mjOBJ_BODY, world.group().finger_links[f].c_str());
  target_qpos_z_ = world.model()->jnt_qposadr[world.model()->body_jntadr[target_body_]] + 2;
  start_z_ = session_.data()->qpos[target_qpos_z_];
}

JointVector GraspRun::RunPhase(const char* phase, double duration_s, const Reference& ref) {
  const int steps = static_cast<int>(std::ceil(duration_s / options_.timestep_s - 1e-9));
  JointVector q, qd;
  for (int s = 0; s < steps; ++s) {
    ref(s * options_.timestep_s, &q, &qd);
    Observe(phase, q, s);
    session_.SetPlannedReference(q, qd);
    session_.Step();
    CheckContacts(phase);
  }
  ref(duration_s, &q, &qd);
  return q;
}

void CheckGraspPlan(const char* caller, const std::vector<JointVector>& waypoints, double grasp_opening_m) {
  if (waypoints.empty()) throw std::invalid_argument(std::string(caller) + ": empty plan");
  if (!(grasp_opening_m >= 0 && grasp_opening_m <= kMaxFingerOpeningM))
    throw std::invalid_argument(std::string(caller) + ": grasp_opening_m must be in [0, 0.09] m");
}

JointVector GraspRun::RunGraspPhases(const std::vector<JointVector>& waypoints, double grasp_opening_m,
                                     ExecutionResult* result) {
  const TimingLimits limits = Limits();
  std::vector<JointVector> approach = {world_.start_configuration()};
  approach.insert(approach.end(), waypoints.begin(), waypoints.end());
  // Transit at the approach's limits, then the final approach (FinalApproachStart) slower: both end at
  // rest (TimedPath's segments are rest-to-rest), so the split adds no jerk.
  const int final_start = FinalApproachStart(world_, approach, options_.final_approach_distance_m);
  JointVector q = approach.front();
  if (final_start > 0) {
    const TimedPath transit(std::vector<JointVector>(approach.begin(), approach.begin() + final_start + 1), limits);
    q = RunPhase("approach", transit.duration_s(), PathReference(transit));
  }
  if (final_start < static_cast<int>(approach.size()) - 1) {
    TimingLimits slow = limits;
    slow.max_velocity *= options_.final_approach_speed;
    slow.max_acceleration *= options_.final_approach_speed;
    std::vector<JointVector> tail(approach.begin() + final_start, approach.end());
    if (options_.open_before_final_approach) {
      std::vector<JointVector> opened = tail;
      OpenFingersAhead(&opened);
      if (OpeningAheadRepairsThePlan(world_, target_, tail, opened)) {
        tail = std::move(opened);
        const TimedPath open_first({q, tail.front()}, limits);
        q = RunPhase("approach", open_first.duration_s(), PathReference(open_first));
      }
    }
    const TimedPath final_approach(tail, slow);
    q = RunPhase("approach", final_approach.duration_s(), PathReference(final_approach));
  }

  JointVector q_open = q;
  q_open.tail<kDof - kArmDof>().setConstant(grasp_opening_m / 2);
  const TimedPath open_path({q, q_open}, limits);
  q = RunPhase("open", open_path.duration_s(), PathReference(open_path));

  q = RunPhase("close", options_.close_duration_s + options_.close_settle_s,
               FingerRampReference(q, -options_.close_overtravel_m, options_.close_duration_s));
  result->finger_object_contacts_after_close = FingerTargetContacts(nullptr);

  const TimedPath lift_path(
      CartesianWaypoints(world_, target_, q, Eigen::Vector3d(0, 0, options_.lift_height_m), options_.lift_ik_steps), limits);
  q = RunPhase("lift", lift_path.duration_s(), PathReference(lift_path));
  RunPhase("hold", options_.hold_duration_s, HoldReference(q));
  return q;
}

int GraspRun::FingerTargetContacts(bool* both) const {
  const mjModel* m = session_.model();
  const mjData* d = session_.data();
  int count = 0;
  bool touched[2] = {false, false};
  for (int c = 0; c < d->ncon; ++c) {
    const int b1 = m->geom_bodyid[d->contact[c].geom1], b2 = m->geom_bodyid[d->contact[c].geom2];
    for (int f = 0; f < 2; ++f)
      if ((b1 == finger_body_[f] && b2 == target_body_) || (b2 == finger_body_[f] && b1 == target_body_)) {
        ++count;
        touched[f] = true;
      }
  }
  if (both) *both = touched[0] && touched[1];
  return count;
}

void GraspRun::Measure(ExecutionResult* r) const {
  r->object_height_gain_m = session_.data()->qpos[target_qpos_z_] - start_z_;
  FingerTargetContacts(&r->object_between_fingers);
}

void GraspRun::Finish(const char* phase, ExecutionResult* r) {
  RecordFrame(phase);
  Measure(r);
  r->sim_time_s = session_.time_s();
  r->frames = std::move(frames_);
  r->collisions = std::move(collisions_);
  r->collision = collision_;
  r->max_joint_tracking_error = max_joint_error_;
  r->max_cartesian_tracking_error_m = max_cartesian_error_;
}

void GraspRun::Observe(const char* phase, const JointVector& q_ref, int step) {
  const JointVector q = session_.PlannedPositions();
  max_joint_error_ = std::max(max_joint_error_, (q - q_ref).head<kArmDof>().cwiseAbs().maxCoeff());
  if (step % kCartesianErrorEverySteps == 0) {
    kin_.SetConfiguration(q_ref);
    const Eigen::Vector3d p_ref = kin_.FramePose(site_).position;
    kin_.SetConfiguration(q);
    max_cartesian_error_ = std::max(max_cartesian_error_, (kin_.FramePose(site_).position - p_ref).norm());
  }
  if (options_.record_fps > 0 && session_.time_s() >= next_frame_s_ - 1e-9) {
    RecordFrame(phase);
    next_frame_s_ += 1.0 / options_.record_fps;
  }
}

void GraspRun::RecordFrame(const char* phase) {
  const mjData* d = session_.data();
  frames_.push_back({d->time, std::vector<double>(d->qpos, d->qpos + session_.model()->nq), phase});
}

// Robot contacts with anything but the target, and robot self contacts, are collisions.
void GraspRun::CheckContacts(const char* phase) {
  const mjModel* m = session_.model();
  const mjData* d = session_.data();
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const bool r1 = world_.IsRobotGeom(con.geom1), r2 = world_.IsRobotGeom(con.geom2);
    if ((!r1 && !r2) || con.dist >= 0) continue;
    const int other = r1 ? con.geom2 : con.geom1;
    if (!(r1 && r2) && m->geom_bodyid[other] == target_body_) continue;
    collision_ = true;
    const auto key = std::make_pair(std::min(con.geom1, con.geom2), std::max(con.geom1, con.geom2));
    if (static_cast<int>(collisions_.size()) >= options_.max_reported_collisions || !seen_.insert(key).second)
      continue;
    char when[64];
    std::snprintf(when, sizeof(when), " at t=%.2fs (%s)", d->time, phase);
    collisions_.push_back(GeomName(m, con.geom1) + "|" + GeomName(m, con.geom2) + when);
  }
}

}  // namespace switchopt
