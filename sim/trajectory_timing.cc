#include "sim/trajectory_timing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace switchopt {
namespace {

constexpr double kPeakVelocityRatio = 1.875;  // max s'(u) of the quintic
constexpr double kPeakAccelRatio = 5.7735;    // max |s''(u)| = 10/sqrt(3)
constexpr double kPeakJerkRatio = 60.0;       // max |s'''(u)| = |60 - 360u + 360u^2|, at u = 0 and 1

double SegmentDuration(const JointVector& delta, const TimingLimits& limits) {
  double t = limits.min_segment_duration_s;
  for (int i = 0; i < kDof; ++i) {
    const double d = std::abs(delta[i]);
    t = std::max(t, kPeakVelocityRatio * d / limits.max_velocity[i]);
    t = std::max(t, std::sqrt(kPeakAccelRatio * d / limits.max_acceleration));
  }
  return t;
}

}  // namespace

TimedPath::TimedPath(const std::vector<JointVector>& waypoints, const TimingLimits& limits) : waypoints_(waypoints) {
  if (waypoints.empty()) throw std::invalid_argument("TimedPath: no waypoints");
  for (const JointVector& q : waypoints)
    if (!q.allFinite()) throw std::invalid_argument("TimedPath: non-finite waypoint");
  if (!(limits.max_velocity.array() > 0).all() || !(limits.max_acceleration > 0) ||
      !(limits.min_segment_duration_s >= 0))
    throw std::invalid_argument("TimedPath: velocity/acceleration limits must be > 0");
  knot_times_s_.assign(1, 0.0);
  for (size_t k = 1; k < waypoints.size(); ++k) {
    const JointVector delta = waypoints[k] - waypoints[k - 1];
    // Repeated waypoints cost no time: the robot is already there.
    const double dt = delta.isZero(0.0) ? 0.0 : SegmentDuration(delta, limits);
    knot_times_s_.push_back(knot_times_s_.back() + dt);
  }
}

void TimedPath::Sample(double t_s, JointVector* q, JointVector* qd) const {
  const double t = std::clamp(t_s, 0.0, duration_s());
  // Segment k ends at the first knot at or after t; a zero-length segment is only ever hit at its end.
  const auto it = std::lower_bound(knot_times_s_.begin(), knot_times_s_.end(), t);
  const size_t k = std::max<size_t>(1, static_cast<size_t>(it - knot_times_s_.begin()));
  if (k >= waypoints_.size()) {
    *q = waypoints_.back();
    qd->setZero();
    return;
  }
  const double t0 = knot_times_s_[k - 1], T = knot_times_s_[k] - t0;
  const JointVector delta = waypoints_[k] - waypoints_[k - 1];
  if (T <= 0) {
    *q = waypoints_[k];
    qd->setZero();
    return;
  }
  const double u = std::clamp((t - t0) / T, 0.0, 1.0);
  const double s = u * u * u * (10 + u * (-15 + 6 * u));
  const double ds = 30 * u * u * (1 - u) * (1 - u) / T;
  *q = waypoints_[k - 1] + s * delta;
  *qd = ds * delta;
}

double TimedPath::MaxJerk() const {
  double jerk = 0;
  for (size_t k = 1; k < waypoints_.size(); ++k) {
    const double dt = knot_times_s_[k] - knot_times_s_[k - 1];
    if (dt > 0)
      jerk = std::max(jerk, kPeakJerkRatio * (waypoints_[k] - waypoints_[k - 1]).cwiseAbs().maxCoeff() / (dt * dt * dt));
  }
  return jerk;
}

}  // namespace switchopt
