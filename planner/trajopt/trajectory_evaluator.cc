#include "planner/trajopt/trajectory_evaluator.h"

#include <cmath>
#include <stdexcept>

namespace switchopt {

TrajectoryEvaluator::TrajectoryEvaluator(const World& world, const ProblemOptions& options,
                                         const std::string& target_object)
    : world_(world),
      options_(options),
      kin_(world),
      approach_query_(world, options.margins.Transit(), target_object),
      grasp_query_(world, options.margins.FinalApproach(), target_object),
      grasp_site_(world.FrameSite(world.grasp_frame())),
      cache_(options.num_waypoints) {
  for (int i = 0; i + 1 < options.num_waypoints; ++i) AddSegmentSample(i, 0.5);
  if (std::abs(world.query_distance_m() - options.query_distance_m) > 1e-12)
    throw std::invalid_argument("TrajectoryEvaluator: the World's query distance differs from the problem's");
}

const WaypointState& TrajectoryEvaluator::Waypoint(int i, const JointVector& q, bool with_gradients) {
  return Cached(&cache_.at(i), q, with_gradients, QueryFor(i));
}

void TrajectoryEvaluator::AddSegmentSample(int segment, double t) {
  if (segment < 0 || segment + 1 >= options_.num_waypoints || !(t > 0.0 && t < 1.0))
    throw std::invalid_argument("segment sample outside the trajectory");
  samples_.push_back({segment, t, WaypointState{}});
}

const WaypointState& TrajectoryEvaluator::Sample(size_t k, const JointVector& q_sample, bool with_gradients) {
  SegmentSample& s = samples_.at(k);
  return Cached(&s.state, q_sample, with_gradients, QueryFor(s.segment));
}

const CollisionQuery& TrajectoryEvaluator::QueryFor(int waypoint) const {
  return waypoint >= options_.standoff_waypoint() ? grasp_query_ : approach_query_;
}

const WaypointState& TrajectoryEvaluator::Cached(WaypointState* state, const JointVector& q, bool with_gradients,
                                                 const CollisionQuery& query) {
  WaypointState& s = *state;
  if (s.valid && s.q == q) {
    if (s.with_gradients || !with_gradients) return s;
    kin_.SetConfiguration(q);  // same pairs: only the Jacobians are missing
    s.jacobian = kin_.Jacobian(grasp_site_);
    query.AddGradients(kin_, &s.contacts);
    s.with_gradients = true;
    return s;
  }
  kin_.SetConfiguration(q);
  s.q = q;
  s.T_world_grasp = kin_.FramePose(grasp_site_);
  s.jacobian = with_gradients ? kin_.Jacobian(grasp_site_) : FrameJacobian::Zero();
  query.Query(kin_, with_gradients, &s.contacts);
  s.with_gradients = with_gradients;
  s.valid = true;
  return s;
}

CostBreakdown TrajectoryEvaluator::Costs(const Trajectory& x, const GraspTarget& target, bool with_gradients) {
  const ProblemOptions& o = options_;
  CostBreakdown c;
  for (int i = 1; i < o.num_waypoints; ++i) {
    c.velocity += o.w_velocity * (x[i] - x[i - 1]).squaredNorm();
    const Pose& a = Waypoint(i - 1, x[i - 1], with_gradients).T_world_grasp;
    const Pose& b = Waypoint(i, x[i], with_gradients).T_world_grasp;
    c.cartesian += WeightedPoseCost(ComputePoseResidual(b, a), o.w_cartesian_pos, o.w_cartesian_rot);
  }
  const int last = o.num_waypoints - 1, sw = o.standoff_waypoint();
  c.goal = WeightedPoseCost(ComputePoseResidual(Waypoint(last, x[last], false).T_world_grasp, target.T_world_grasp),
                            o.w_goal_pos, o.w_goal_rot);
  c.standoff = WeightedPoseCost(ComputePoseResidual(Waypoint(sw, x[sw], false).T_world_grasp, target.T_world_standoff),
                                o.w_standoff_pos, o.w_standoff_rot);
  return c;
}

MeritTerms TrajectoryEvaluator::Evaluate(const Trajectory& x, const GraspTarget& target, bool with_gradients) {
  if (static_cast<int>(x.size()) != options_.num_waypoints)
    throw std::invalid_argument("trajectory has " + std::to_string(x.size()) + " waypoints, the problem " +
                                std::to_string(options_.num_waypoints));
  MeritTerms t;
  t.cost = Costs(x, target, with_gradients);
  double sum_sq = 0;
  t.min_distance_m = options_.query_distance_m;
  auto add = [&](const WaypointState& s) {
    for (const ContactPair& p : s.contacts) {
      const double v = p.violation_m();
      sum_sq += v * v;
      t.violation_l1 += v;
      t.max_violation_m = std::max(t.max_violation_m, v);
      t.min_distance_m = std::min(t.min_distance_m, p.distance_m);
    }
  };
  for (int i = 0; i < options_.num_waypoints; ++i) add(Waypoint(i, x[i], with_gradients));
  for (size_t k = 0; k < samples_.size(); ++k)
    add(Sample(k, SampleConfiguration(x, samples_[k].segment, samples_[k].t), with_gradients));
  t.violation_l2 = std::sqrt(sum_sq);
  return t;
}

}  // namespace switchopt
