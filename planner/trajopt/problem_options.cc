#include "planner/trajopt/problem_options.h"

#include <cmath>

namespace switchopt {

std::string ProblemOptions::Validate() const {
  if (num_waypoints < 4 || num_waypoints > 500) return "num_waypoints must be in [4, 500]";
  if (standoff_from_end < 2 || standoff_from_end > num_waypoints - 2)
    return "standoff_from_end must be in [2, num_waypoints - 2]";
  for (double w : {w_velocity, w_cartesian_pos, w_cartesian_rot, w_goal_pos, w_goal_rot, w_standoff_pos,
                   w_standoff_rot})
    if (!(w >= 0.0 && std::isfinite(w))) return "cost weights must be finite and >= 0";
  if (finger_open_waypoints < 1) return "finger_open_waypoints must be >= 1";
  if (!(finger_tolerance_m > 0.0 && finger_tolerance_m < 0.045)) return "finger_tolerance_m must be in (0, 0.045)";
  if (const std::string m = margins.Validate(); !m.empty()) return m;
  // A margin at or beyond the query distance could never be enforced: pairs are not seen that far out.
  const double largest = std::max({margins.environment_m, margins.self_m, margins.gripper_environment_m,
                                   margins.gripper_final_approach_m, margins.gripper_target_m});
  if (!(query_distance_m > largest && query_distance_m <= 0.3))
    return "query_distance_m must exceed every safety margin and be <= 0.3";
  return "";
}

}  // namespace switchopt
