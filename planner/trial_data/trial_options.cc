#include "planner/trial_data/trial_options.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace switchopt {

const std::vector<std::string>& MethodNames() {
  static const std::vector<std::string> names = {"single", "multi", "switchopt", "switchopt-noexplore",
                                                 "switchopt-fullseed", "ompl", "ompl-sequential",
                                                 "ompl-optimal"};
  return names;
}

std::string MethodList() {
  std::string list;
  for (const std::string& m : MethodNames()) list += (list.empty() ? "" : ", ") + m;
  return list;
}

std::string OmplOptions::Validate() const {
  for (double t : {goal_set_time_s, candidate_time_s, total_time_s, optimal_time_s, simplify_time_s})
    if (!(t > 0 && t <= 3600)) return "OMPL time budgets must be in (0, 3600] s";
  if (!(padding_m >= 0 && padding_m <= 0.05)) return "OMPL padding must be in [0, 0.05] m";
  if (!(cartesian_step_m > 0 && cartesian_step_m <= 0.1)) return "OMPL Cartesian step must be in (0, 0.1] m";
  if (!(min_approach_fraction > 0 && min_approach_fraction <= 1)) return "OMPL approach fraction must be in (0, 1]";
  return "";
}

std::string SwitchOptOptions::Validate() const {
  if (!(lambda_sw >= 0 && rho_tail >= 0 && rho_ik >= 0)) return "lambda_sw, rho_tail and rho_ik must be >= 0";
  if (w_slope < 2) return "w_slope must be >= 2";
  if (!(epsilon_explore >= 0 && epsilon_explore <= 1)) return "epsilon_explore must be in [0, 1]";
  if (n_it < 1) return "n_it must be >= 1";
  if (!(tau_abs >= 0 && tau_rel >= 0)) return "tau_abs and tau_rel must be >= 0";
  if (horizon_min < 1 || horizon_max < horizon_min) return "horizon range must satisfy 1 <= min <= max";
  if (!std::isfinite(b_cold_initial) || b_cold_initial > 0) return "b_cold_initial must be finite and <= 0";
  if (refine_max_steps < 0) return "refine_max_steps must be >= 0";
  return "";
}

std::string TrialOptions::Validate() const {
  if (std::find(MethodNames().begin(), MethodNames().end(), method) == MethodNames().end())
    return "unknown method '" + method + "' (" + MethodList() + ")";
  if (arm != "right" && arm != "left" && arm != "both") return "unknown arm '" + arm + "' (right, left, both)";
  if (arm_rule != "ranked" && arm_rule != "all") return "unknown arm rule '" + arm_rule + "' (ranked, all)";
  if (!(arm_enough_merit >= 0)) return "arm_enough_merit must be >= 0";
  if ((scene == kSceneFromFile) != !scene_file.empty())
    return "a trial's scene is either a shipped id (scene >= 0) or a file (scene_file with scene = -1)";
  if (scene < kSceneFromFile) return "scene ids are >= 0";
  if (grasps < 1 || grasps > 5000) return "grasps must be in [1, 5000]";
  if (const std::string e = ValidateStandoff(standoff_m); !e.empty()) return e;
  if (repair_rounds < 0 || repair_rounds > 100) return "repair_rounds must be in [0, 100]";
  if (threads < 0 || threads > 256) return "threads must be in [0, 256]";
  if (!(success_merit > 0)) return "success merit threshold must be > 0";
  if (ompl.padding_m >= problem.query_distance_m)
    return "OMPL padding must be below the query distance (closer pairs only are reported)";
  for (const std::string& e : {problem.Validate(), sqp.Validate(), ik.Validate(), switchopt.Validate(), ompl.Validate(), pick_and_place.Validate()})
    if (!e.empty()) return e;
  return "";
}

int TrialOptions::ResolvedThreads() const {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace switchopt
