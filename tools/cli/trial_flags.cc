#include "tools/cli/trial_flags.h"

#include <cstdio>

namespace switchopt {

void ReadTrialTuningFlags(Flags& f, TrialOptions* o) {
  o->arm = f.String("arm", o->arm);
  o->grasps = static_cast<int>(f.Int("grasps", o->grasps, 1, 5000));
  o->grasp_seed = static_cast<uint64_t>(f.Int("grasp-seed", static_cast<long>(o->grasp_seed), 0, 1L << 62));
  o->threads = static_cast<int>(f.Int("threads", o->threads, 0, 256));
  o->success_merit = f.Double("success-merit", o->success_merit, 1e-9, 1e9);
  o->repair_rounds = static_cast<int>(f.Int("repair-rounds", o->repair_rounds, 0, 100));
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
  p.margins.gripper_final_approach_m =
      f.Double("margin-gripper-final", p.margins.gripper_final_approach_m, 0.0, 0.2);
  p.margins.gripper_target_m = f.Double("margin-target", p.margins.gripper_target_m, 0.0, 0.2);
  p.query_distance_m = f.Double("query-distance", p.query_distance_m, 0.001, 0.3);
  SqpOptions& s = o->sqp;
  s.initial_trust_box = f.Double("trust-box", s.initial_trust_box, 1e-6, 10.0);
  s.initial_penalty = f.Double("penalty", s.initial_penalty, 1e-6, 1e9);
  s.max_steps = static_cast<int>(f.Int("max-steps", s.max_steps, 1, 100000));
  s.stagnation_window = static_cast<int>(f.Int("stagnation-window", s.stagnation_window, 1, 10000));
  s.stagnation_rel = f.Double("stagnation-rel", s.stagnation_rel, 0.0, 1.0);
  s.subproblem_iterations = static_cast<int>(f.Int("subproblem-iterations", s.subproblem_iterations, 1, 1000));
  s.subproblem_line_search = f.String("subproblem-line-search", s.subproblem_line_search);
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
  w.stop_when_settled = f.Int("stop-when-settled", w.stop_when_settled ? 1 : 0, 0, 1) == 1;
  OmplOptions& m = o->ompl;
  m.goal_set_time_s = f.Double("ompl-time", m.goal_set_time_s, 1e-3, 3600.0);
  m.candidate_time_s = f.Double("ompl-candidate-time", m.candidate_time_s, 1e-3, 3600.0);
  m.total_time_s = f.Double("ompl-total-time", m.total_time_s, 1e-3, 3600.0);
  m.simplify_time_s = f.Double("ompl-simplify-time", m.simplify_time_s, 1e-3, 3600.0);
  if (const std::string e = o->Validate(); !e.empty()) throw UsageError(e);
}

void ReadSceneFlags(Flags& f, TrialOptions* o, bool required) {
  const std::optional<std::string> id = f.OptionalString("scene");
  const std::optional<std::string> file = f.OptionalString("scene-file");
  if (id && file) throw UsageError("--scene and --scene-file name the scene twice: give one");
  if (file) {
    if (file->empty()) throw UsageError("--scene-file needs a path");
    o->scene = kSceneFromFile;
    o->scene_file = *file;
  } else if (id) {
    const long scene = ParseInt(*id, "--scene");
    if (scene < 0 || scene > (1L << 30)) throw UsageError("--scene must be a scene id (>= 0), got " + *id);
    o->scene = static_cast<int>(scene);
    o->scene_file.clear();
  } else if (required) {
    throw UsageError("--scene ID or --scene-file PATH is required");
  }
}

void ReadGraspFileFlags(Flags& f, TrialOptions* o) {
  const std::optional<std::string> file = f.OptionalString("grasp-file");
  const std::optional<std::string> dir = f.OptionalString("grasp-dir");
  if (file && dir) throw UsageError("--grasp-file and --grasp-dir both give the grasps: give one");
  if ((file && file->empty()) || (dir && dir->empty())) throw UsageError("--grasp-file / --grasp-dir need a path");
  if (file) o->grasp_file = *file;
  if (dir) o->grasp_file = *dir + "/" + o->object + ".json";
}

std::string TrialTuningFlagsHelp() {
  // Printed from a default-constructed TrialOptions, so the help can never disagree with the code.
  const TrialOptions o;
  const ProblemOptions& p = o.problem;
  const SqpOptions& s = o.sqp;
  const SwitchOptOptions& w = o.switchopt;
  const OmplOptions& m = o.ompl;
  char buf[2560];
  std::snprintf(buf, sizeof(buf),
                "  --arm right|left|both (%s)  --grasps K (%d)  --grasp-seed N (%lu)  --threads T (0 = all cores)  --success-merit M (%g)\n"
                "  --repair-rounds R (%d)\n"
                "  problem: --waypoints N (%d) --standoff-from-end S (%d) --standoff-m D (%g) --w-velocity (%g)\n"
                "           --w-cartesian-pos (%g) --w-cartesian-rot (%g) --w-goal-pos (%g) --w-goal-rot (%g)\n"
                "           --w-standoff-pos (%g) --w-standoff-rot (%g) --margin-env (%g) --margin-self (%g)\n"
                "           --margin-gripper-env (%g) --margin-gripper-final (%g) --margin-target (%g)\n"
                "           --query-distance (%g)\n"
                "  SQP: --trust-box (%g) --penalty (%g) --max-steps (%d) --stagnation-window (%d) --stagnation-rel (%g)\n"
                "       --subproblem-iterations (%d) --subproblem-line-search bisection|quadratic|cubic (%s)\n"
                "  SwitchOpt: --lambda-sw (%g) --w-slope (%d) --epsilon-explore (%g) --n-it (%d) --tau-abs (%g)\n"
                "           --tau-rel (%g) --horizon-min (%d) --horizon-max (%d) --rho-tail (%g) --rho-ik (%g)\n"
                "           --b-cold-initial (%g) --refine-max-steps (%d) --stop-when-settled 0|1 (%d)\n"
                "  OMPL: --ompl-time S (%g) --ompl-candidate-time S (%g) --ompl-total-time S (%g)\n"
                "        --ompl-simplify-time S (%g)\n",
                o.arm.c_str(), o.grasps, static_cast<unsigned long>(o.grasp_seed), o.success_merit, o.repair_rounds, p.num_waypoints,
                p.standoff_from_end, p.standoff_m, p.w_velocity, p.w_cartesian_pos, p.w_cartesian_rot, p.w_goal_pos,
                p.w_goal_rot, p.w_standoff_pos, p.w_standoff_rot, p.margins.environment_m, p.margins.self_m,
                p.margins.gripper_environment_m, p.margins.gripper_final_approach_m, p.margins.gripper_target_m,
                p.query_distance_m, s.initial_trust_box,
                s.initial_penalty, s.max_steps, s.stagnation_window, s.stagnation_rel, s.subproblem_iterations,
                s.subproblem_line_search.c_str(), w.lambda_sw, w.w_slope,
                w.epsilon_explore, w.n_it, w.tau_abs, w.tau_rel, w.horizon_min, w.horizon_max, w.rho_tail, w.rho_ik,
                w.b_cold_initial, w.refine_max_steps, w.stop_when_settled ? 1 : 0, m.goal_set_time_s,
                m.candidate_time_s, m.total_time_s, m.simplify_time_s);
  return buf;
}

}  // namespace switchopt
