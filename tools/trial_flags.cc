#include "tools/trial_flags.h"

namespace switchopt {

void ReadTrialTuningFlags(Flags& f, TrialOptions* o) {
  o->grasps = static_cast<int>(f.Int("grasps", o->grasps, 1, 5000));
  o->grasp_seed = static_cast<uint64_t>(f.Int("grasp-seed", static_cast<long>(o->grasp_seed), 0, 1L << 62));
  o->threads = static_cast<int>(f.Int("threads", o->threads, 0, 256));
  o->success_merit = f.Double("success-merit", o->success_merit, 1e-9, 1e9);
  ProblemOptions& p = o->problem;
  p.num_waypoints = static_cast<int>(f.Int("waypoints", p.num_waypoints, 4, 500));
  p.standoff_from_end = static_cast<int>(f.Int("standoff-from-end", p.standoff_from_end, 2, 498));
  p.standoff_m = f.Double("standoff-m", p.standoff_m, 0.0, 0.5);
  p.w_velocity = f.Double("w-velocity", p.w_velocity, 0.0, 1e6);
  p.w_cartesian_pos = f.Double("w-cartesian-pos", p.w_cartesian_pos, 0.0, 1e6);
  p.w_cartesian_rot = f.Double("w-cartesian-rot", p.w_cartesian_rot, 0.0, 1e6);
  p.w_goal_pos = f.Double("w-goal-pos", p.w_goal_pos, 0.0, 1e6);
  p.w_goal_rot = f.Double("w-goal-rot", p.w_goal_rot, 0.0, 1e6);
  p.w_standoff_pos = f.Double("w-standoff-pos", p.w_standoff_pos, 0.0, 1e6);
  p.w_standoff_rot = f.Double("w-standoff-rot", p.w_standoff_rot, 0.0, 1e6);
  p.margins.environment_m = f.Double("margin-env", p.margins.environment_m, 0.0, 0.2);
  p.margins.self_m = f.Double("margin-self", p.margins.self_m, 0.0, 0.2);
  p.margins.gripper_environment_m = f.Double("margin-gripper-env", p.margins.gripper_environment_m, 0.0, 0.2);
  p.margins.gripper_target_m = f.Double("margin-target", p.margins.gripper_target_m, 0.0, 0.2);
  p.query_distance_m = f.Double("query-distance", p.query_distance_m, 0.001, 0.3);
  SqpOptions& s = o->sqp;
  s.initial_trust_box = f.Double("trust-box", s.initial_trust_box, 1e-6, 10.0);
  s.initial_penalty = f.Double("penalty", s.initial_penalty, 1e-6, 1e9);
  s.max_steps = static_cast<int>(f.Int("max-steps", s.max_steps, 1, 100000));
  s.stagnation_window = static_cast<int>(f.Int("stagnation-window", s.stagnation_window, 1, 10000));
  s.stagnation_rel = f.Double("stagnation-rel", s.stagnation_rel, 0.0, 1.0);
  SwitchOptOptions& w = o->switchopt;
  w.lambda_sw = f.Double("lambda-sw", w.lambda_sw, 0.0, 1e6);
  w.w_slope = static_cast<int>(f.Int("w-slope", w.w_slope, 2, 10000));
  w.epsilon_explore = f.Double("epsilon-explore", w.epsilon_explore, 0.0, 1.0);
  w.n_it = static_cast<int>(f.Int("n-it", w.n_it, 1, 100000));
  w.tau_abs = f.Double("tau-abs", w.tau_abs, 0.0, 1e6);
  w.tau_rel = f.Double("tau-rel", w.tau_rel, 0.0, 1e6);
  w.horizon_min = static_cast<int>(f.Int("horizon-min", w.horizon_min, 1, 10000));
  w.horizon_max = static_cast<int>(f.Int("horizon-max", w.horizon_max, 1, 10000));
  w.rho_tail = f.Double("rho-tail", w.rho_tail, 0.0, 1e6);
  w.rho_ik = f.Double("rho-ik", w.rho_ik, 0.0, 1e6);
  w.b_cold_initial = f.Double("b-cold-initial", w.b_cold_initial, -100.0, 0.0);
  w.refine_max_steps = static_cast<int>(f.Int("refine-max-steps", w.refine_max_steps, 0, 100000));
  if (const std::string e = o->Validate(); !e.empty()) throw UsageError(e);
}

const char* TrialTuningFlagsHelp() {
  return "  --grasps K (300)  --grasp-seed N (0)  --threads T (0 = all cores)  --success-merit M (0.03)\n"
         "  problem: --waypoints N (30) --standoff-from-end S (6) --standoff-m D (0.10) --w-velocity (0.002)\n"
         "           --w-cartesian-pos (0.05) --w-cartesian-rot (0.005) --w-goal-pos (100) --w-goal-rot (4)\n"
         "           --w-standoff-pos (100) --w-standoff-rot (4) --margin-env (0.01) --margin-self (0.01)\n"
         "           --margin-gripper-env (0.005) --margin-target (0.002) --query-distance (0.025)\n"
         "  SQP: --trust-box (0.1) --penalty (10) --max-steps (300) --stagnation-window (10) --stagnation-rel (1e-3)\n"
         "  SwitchOpt: --lambda-sw (0.05) --w-slope (12) --epsilon-explore (0.1) --n-it (200) --tau-abs (1e-3)\n"
         "           --tau-rel (8e-3) --horizon-min (6) --horizon-max (30) --rho-tail (1e-3) --rho-ik (1e-2)\n"
         "           --b-cold-initial (-0.1) --refine-max-steps (100)\n";
}

}  // namespace switchopt
