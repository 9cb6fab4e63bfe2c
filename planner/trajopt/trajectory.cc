#include "planner/trajopt/trajectory.h"

#include <algorithm>
#include <stdexcept>

namespace switchopt {

double FingerSchedule(const ProblemOptions& options, double opening_m, int waypoint) {
  const int sw = options.standoff_waypoint();
  const int open_at = std::min(options.num_waypoints - 1, sw + options.finger_open_waypoints);
  if (waypoint <= sw) return 0.0;
  if (waypoint >= open_at) return 0.5 * opening_m;
  return 0.5 * opening_m * static_cast<double>(waypoint - sw) / static_cast<double>(open_at - sw);
}

void WaypointBounds(const ProblemOptions& options, const JointVector& lower_limits, const JointVector& upper_limits,
                    double opening_m, int waypoint, JointVector* lower, JointVector* upper) {
  *lower = lower_limits;
  *upper = upper_limits;
  const double f = FingerSchedule(options, opening_m, waypoint);
  // While they open, the fingers may open ahead of the schedule, up to the grasp's opening: the ~0.1 m
  // fingers straddle the target early in the approach, and opening wider is the only local move that
  // clears both sides of it at once (the arm's moves bring one finger nearer as the other clears).
  const bool opening = waypoint > options.standoff_waypoint() && f < 0.5 * opening_m;
  const double most = opening ? 0.5 * opening_m : f;
  for (int k = kFingerIndex0; k < kDof; ++k) {
    (*lower)[k] = std::max(lower_limits[k], f - options.finger_tolerance_m);
    (*upper)[k] = std::min(upper_limits[k], most + options.finger_tolerance_m);
  }
}

namespace {

// Linear interpolation between waypoints a (at index ia) and b (at index ib), filling (ia, ib].
void Interpolate(Trajectory* x, int ia, int ib, const JointVector& a, const JointVector& b) {
  for (int i = ia + 1; i <= ib; ++i) {
    const double s = static_cast<double>(i - ia) / static_cast<double>(ib - ia);
    (*x)[i] = a + s * (b - a);
  }
}

void ApplyFingerSchedule(const ProblemOptions& options, double opening_m, int first, Trajectory* x) {
  for (int i = first; i < options.num_waypoints; ++i)
    (*x)[i].tail<kDof - kFingerIndex0>().setConstant(FingerSchedule(options, opening_m, i));
}

}  // namespace

Trajectory InterpolateSeed(const ProblemOptions& options, const JointVector& q_start, const JointVector& q_standoff,
                           const JointVector& q_grasp, double opening_m) {
  return RebuildTail(options, Trajectory{q_start}, 1, q_standoff, q_grasp, opening_m);
}

Trajectory RebuildTail(const ProblemOptions& options, const Trajectory& head, int first_free,
                       const JointVector& q_standoff, const JointVector& q_grasp, double opening_m) {
  const int n = options.num_waypoints, sw = options.standoff_waypoint();
  if (first_free < 1 || first_free > sw || static_cast<int>(head.size()) < first_free)
    throw std::invalid_argument("RebuildTail: the free tail must start in [1, standoff_wp] within the head");
  Trajectory x(n);
  std::copy(head.begin(), head.begin() + first_free, x.begin());
  Interpolate(&x, first_free - 1, sw, x[first_free - 1], q_standoff);
  Interpolate(&x, sw, n - 1, q_standoff, q_grasp);
  ApplyFingerSchedule(options, opening_m, first_free, &x);
  return x;
}

}  // namespace switchopt
