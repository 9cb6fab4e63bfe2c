#include "sim/executor.h"

#include <chrono>
#include <stdexcept>

#include "sim/grasp_run.h"
#include "sim/option_check.h"

namespace switchopt {
namespace {

using option_check::Check;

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
        Check(final_approach_distance_m >= 0, "final_approach_distance_m must be >= 0"),
        Check(final_approach_speed > 0 && final_approach_speed <= 1, "final_approach_speed must be in (0, 1]"),
        Check(!open_before_final_approach || final_approach_distance_m > 0,
              "open_before_final_approach needs final_approach_distance_m > 0"),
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
        Check(max_reported_collisions >= 0, "max_reported_collisions must be >= 0"),
        Check(contact_timeconst_steps == 0 || contact_timeconst_steps >= 2, "contact_timeconst_steps must be 0 or >= 2"),
        Check(friction_impratio >= 1, "friction_impratio must be >= 1"),
        Check(max_contact_depth_m >= 0, "max_contact_depth_m must be >= 0")})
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
  CheckGraspPlan("ExecuteGrasp", waypoints, grasp_opening_m);
  const auto wall_start = std::chrono::steady_clock::now();
  GraspRun run(world, target_object, options);
  ExecutionResult result;
  run.RunGraspPhases(waypoints, grasp_opening_m, &result);
  run.Finish("hold", &result);
  Judge(options, &result);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.real_time_factor = result.wall_time_s > 0 ? result.sim_time_s / result.wall_time_s : 0.0;
  return result;
}

}  // namespace switchopt
