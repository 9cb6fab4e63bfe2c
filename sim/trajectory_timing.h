// Time parameterization of a joint-space waypoint path for execution.
//
// The robot stops at every waypoint: each segment q_k -> q_{k+1} is a straight line in joint space
// traversed with the minimum-jerk (quintic) profile
//     q(t) = q_k + s(t/T_k) (q_{k+1} - q_k),   s(u) = 10u^3 - 15u^4 + 6u^5,
// whose peak speed is 1.875x the average and peak acceleration 5.7735 Delta/T^2. The duration is the
// smallest T_k that keeps every joint within its limits:
//     T_k = max( max_i 1.875 |Delta_i| / v_i,  max_i sqrt(5.7735 |Delta_i| / a_max),  min_segment_duration )
// with v_i the allowed speed of joint i. Stop-and-go keeps the executed path exactly on the polyline the
// planner collision-checked (a spline through the waypoints would cut corners) at the price of ~1.9x the
// duration of a constant-speed traversal.
#pragma once

#include <vector>

#include "models/tiago_setup.h"

namespace switchopt {

struct TimingLimits {
  JointVector max_velocity;          // per joint, rad/s or m/s (already scaled); every entry > 0
  double max_acceleration = 2.0;     // same bound for every joint, rad/s^2 or m/s^2; > 0
  double min_segment_duration_s = 0.02;  // floor for tiny segments (also for zero-length ones: 0 is allowed)
};

class TimedPath {
 public:
  // Throws std::invalid_argument for an empty path, non-finite waypoints or non-positive limits.
  TimedPath(const std::vector<JointVector>& waypoints, const TimingLimits& limits);

  double duration_s() const { return knot_times_s_.back(); }
  // Reference position and velocity at time t (clamped to [0, duration]).
  void Sample(double t_s, JointVector* q, JointVector* qd) const;
  const std::vector<double>& knot_times_s() const { return knot_times_s_; }  // time of each waypoint
  const std::vector<JointVector>& waypoints() const { return waypoints_; }
  // The largest |d^3q/dt^3| of any joint (rad/s^3; m/s^3 for the torso and fingers): 60 |Delta_i| / T_k^3,
  // the quintic's third derivative at the start and end of each segment (the profile starts and stops
  // with zero velocity and acceleration, not zero jerk).
  double MaxJerk() const;

 private:
  std::vector<JointVector> waypoints_;
  std::vector<double> knot_times_s_;  // knot_times_s_[0] = 0, one per waypoint
};

}  // namespace switchopt
