#include "sim/executor.h"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <stdexcept>

#include "models/pose_math.h"
#include "sim/collision_query.h"
#include "sim/kinematics.h"
#include "sim/physics_session.h"
#include "sim/pose_ik.h"
#include "sim/trajectory_timing.h"

namespace switchopt {
namespace {

constexpr double kMaxFingerOpeningM = 0.09;  // both fingers at their 0.045 stop
// Cartesian tracking error needs two FK evaluations; every 5 steps (10 ms at the default timestep)
// resolves the error's time course well and keeps the cost off the physics loop.
constexpr int kCartesianErrorEverySteps = 5;
constexpr int kLiftIkIterations = 5;  // pose IK steps per lift waypoint (each a 1 cm move by default)

std::string Check(bool ok, const std::string& what) { return ok ? "" : what; }

// Reference of the planning group at time t since the phase started.
using Reference = std::function<void(double t_s, JointVector* q, JointVector* qd)>;

// The clearances the lift must keep, as rows to stack under its pose IK steps: for each robot pair nearer
// than its margin, other than the gripper against the held object, d(q + dq) ~ d + g dq should reach the
// margin, so the step slides the elbow away from the head rather than into it.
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

// Waypoints that move the grasping frame lift_m straight up at constant orientation, starting at q0,
// keeping the planner's clearances (self and environment; the held object excepted) where the straight
// lift allows. The torso lift joint is vertical and carries both arms and the head, so raising it lifts
// the hand without changing any arm-body distance; pose IK steps of torso + arm (sim/pose_ik.h), with the
// violated clearances stacked in, take what the torso's limit leaves.
std::vector<JointVector> LiftWaypoints(const World& world, const std::string& target, const JointVector& q0,
                                       double lift_m, int steps) {
  Kinematics kin(world);  // full model: the clearances
  PoseIk ik(world);
  const CollisionQuery query(world, CollisionMargins{}, target);
  kin.SetConfiguration(q0);
  const Pose T0 = kin.FramePose(world.FrameSite(world.grasp_frame()));
  std::vector<JointVector> path = {q0};
  JointVector q = q0;
  const double torso_top = world.upper_limits()[kTorsoIndex];
  for (int k = 1; k <= steps; ++k) {
    const Pose T = MakePose(T0.position + Eigen::Vector3d(0, 0, lift_m * k / steps), T0.rotation);
    q[kTorsoIndex] = std::min(q0[kTorsoIndex] + lift_m * k / steps, torso_top);
    for (int it = 0; it < kLiftIkIterations; ++it) {
      kin.SetConfiguration(q);
      q = ik.Step(q, T, ViolatedClearances(query, kin));
    }
    q.tail<kDof - kArmDof>() = q0.tail<kDof - kArmDof>();  // fingers keep squeezing
    path.push_back(q);
  }
  return path;
}

// The bookkeeping of one execution: steps the session through phases and judges what happens.
class GraspRun {
 public:
  GraspRun(const World& world, const std::string& target, const ExecutionOptions& options)
      : world_(world),
        options_(options),
        session_(world, options.timestep_s, options.gravity_compensation),
        kin_(world),
        site_(world.FrameSite(world.grasp_frame())),
        target_body_(world.ObjectBody(target)) {
    session_.SetFingerForceLimit(options.close_force_n, options.close_overtravel_m);
    for (int f = 0; f < 2; ++f) finger_body_[f] = mj_name2id(world.model(), mjOBJ_BODY, world.group().finger_links[f].c_str());
    target_qpos_z_ = world.model()->jnt_qposadr[world.model()->body_jntadr[target_body_]] + 2;
    start_z_ = session_.data()->qpos[target_qpos_z_];
  }

  TimingLimits Limits() const { return ExecutionTimingLimits(world_, options_); }

  // Tracks `ref` for duration_s; returns the reference at the end of the phase.
  JointVector RunPhase(const char* phase, double duration_s, const Reference& ref) {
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

  int FingerTargetContacts(bool* both) const {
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

  void Finish(ExecutionResult* r) {
    RecordFrame("hold");
    r->object_height_gain_m = session_.data()->qpos[target_qpos_z_] - start_z_;
    FingerTargetContacts(&r->object_between_fingers);
    r->sim_time_s = session_.time_s();
    r->frames = std::move(frames_);
    r->collisions = std::move(collisions_);
    r->collision = collision_;
    r->max_joint_tracking_error = max_joint_error_;
    r->max_cartesian_tracking_error_m = max_cartesian_error_;
  }

 private:
  void Observe(const char* phase, const JointVector& q_ref, int step) {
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

  void RecordFrame(const char* phase) {
    const mjData* d = session_.data();
    frames_.push_back({d->time, std::vector<double>(d->qpos, d->qpos + session_.model()->nq), phase});
  }

  // Robot contacts with anything but the target, and robot self contacts, are collisions.
  void CheckContacts(const char* phase) {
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

  const World& world_;
  const ExecutionOptions& options_;
  PhysicsSession session_;
  Kinematics kin_;  // FK for the Cartesian tracking error
  const int site_;
  const int target_body_;
  int finger_body_[2] = {-1, -1};
  int target_qpos_z_ = 0;
  double start_z_ = 0.0;
  double next_frame_s_ = 0.0;
  bool collision_ = false;
  std::set<std::pair<int, int>> seen_;
  std::vector<std::string> collisions_;
  std::vector<ExecutionFrame> frames_;
  double max_joint_error_ = 0.0;
  double max_cartesian_error_ = 0.0;
};

Reference PathReference(const TimedPath& path) {
  return [&path](double t, JointVector* q, JointVector* qd) { path.Sample(t, q, qd); };
}

// Finger references ramp linearly from their current value to `closed` over ramp_s, then stay. The
// velocity feed-forward is left at zero: it would add squeeze force outside the actuators' forcerange.
Reference CloseReference(const JointVector& q_open, double closed, double ramp_s) {
  return [q_open, closed, ramp_s](double t, JointVector* q, JointVector* qd) {
    const double u = std::min(1.0, t / ramp_s);
    *q = q_open;
    for (int i = kFingerIndex0; i < kDof; ++i) (*q)[i] = q_open[i] + u * (closed - q_open[i]);
    qd->setZero();
  };
}

Reference HoldReference(const JointVector& q_hold) {
  return [q_hold](double, JointVector* q, JointVector* qd) {
    *q = q_hold;
    qd->setZero();
  };
}

void Judge(const ExecutionOptions& options, ExecutionResult* r) {
  char buf[160];
  if (r->collision) {
    r->failure_reason = "collision: " + (r->collisions.empty() ? std::string("robot contact") : r->collisions[0]);
  } else if (r->object_height_gain_m < options.min_height_gain_m) {
    std::snprintf(buf, sizeof(buf), "not lifted: height gain %.3f m < %.3f m", r->object_height_gain_m,
                  options.min_height_gain_m);
    r->failure_reason = buf;
  } else if (!r->object_between_fingers) {
    r->failure_reason = "object not held between both fingers after the hold";
  }
  r->success = r->failure_reason.empty();
}

}  // namespace

std::string ExecutionOptions::Validate() const {
  for (const std::string& e :
       {Check(velocity_scale > 0 && velocity_scale <= 1, "velocity_scale must be in (0, 1]"),
        Check(max_acceleration > 0, "max_acceleration must be > 0"),
        Check(min_segment_duration_s >= 0, "min_segment_duration_s must be >= 0"),
        Check(close_force_n > 0 && close_force_n <= 16, "close_force_n must be in (0, 16] N"),
        Check(close_overtravel_m >= 0, "close_overtravel_m must be >= 0"),
        Check(close_duration_s > 0, "close_duration_s must be > 0"),
        Check(close_settle_s >= 0, "close_settle_s must be >= 0"),
        Check(lift_height_m > 0, "lift_height_m must be > 0"),
        Check(lift_ik_steps >= 1, "lift_ik_steps must be >= 1"),
        Check(hold_duration_s >= 0, "hold_duration_s must be >= 0"),
        Check(timestep_s > 0 && timestep_s <= 0.01, "timestep_s must be in (0, 0.01]"),
        Check(record_fps >= 0, "record_fps must be >= 0"),
        Check(min_height_gain_m >= 0, "min_height_gain_m must be >= 0"),
        Check(max_reported_collisions >= 0, "max_reported_collisions must be >= 0")})
    if (!e.empty()) return "ExecutionOptions: " + e;
  return "";
}

TimingLimits ExecutionTimingLimits(const World& world, const ExecutionOptions& options) {
  TimingLimits l;
  l.max_velocity = world.velocity_limits() * options.velocity_scale;
  l.max_acceleration = options.max_acceleration;
  l.min_segment_duration_s = options.min_segment_duration_s;
  return l;
}

ExecutionResult ExecuteGrasp(const World& world, const std::vector<JointVector>& waypoints,
                             const std::string& target_object, double grasp_opening_m,
                             const ExecutionOptions& options) {
  if (const std::string err = options.Validate(); !err.empty()) throw std::invalid_argument(err);
  if (waypoints.empty()) throw std::invalid_argument("ExecuteGrasp: empty plan");
  if (!(grasp_opening_m >= 0 && grasp_opening_m <= kMaxFingerOpeningM))
    throw std::invalid_argument("ExecuteGrasp: grasp_opening_m must be in [0, 0.09] m");
  const auto wall_start = std::chrono::steady_clock::now();
  GraspRun run(world, target_object, options);
  const TimingLimits limits = run.Limits();

  std::vector<JointVector> approach = {world.start_configuration()};
  approach.insert(approach.end(), waypoints.begin(), waypoints.end());
  const TimedPath approach_path(approach, limits);
  JointVector q = run.RunPhase("approach", approach_path.duration_s(), PathReference(approach_path));

  JointVector q_open = q;
  q_open.tail<kDof - kArmDof>().setConstant(grasp_opening_m / 2);
  const TimedPath open_path({q, q_open}, limits);
  q = run.RunPhase("open", open_path.duration_s(), PathReference(open_path));

  q = run.RunPhase("close", options.close_duration_s + options.close_settle_s,
                   CloseReference(q, -options.close_overtravel_m, options.close_duration_s));
  ExecutionResult result;
  result.finger_object_contacts_after_close = run.FingerTargetContacts(nullptr);

  const TimedPath lift_path(LiftWaypoints(world, target_object, q, options.lift_height_m, options.lift_ik_steps), limits);
  q = run.RunPhase("lift", lift_path.duration_s(), PathReference(lift_path));
  run.RunPhase("hold", options.hold_duration_s, HoldReference(q));

  run.Finish(&result);
  Judge(options, &result);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.real_time_factor = result.wall_time_s > 0 ? result.sim_time_s / result.wall_time_s : 0.0;
  return result;
}

}  // namespace switchopt
