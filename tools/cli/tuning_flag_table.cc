// The table of tuning flags (tools/cli/tuning_flag.h). Ranges reject values that cannot make sense;
// TrialOptions::Validate checks what depends on several values (e.g. the standoff within the waypoints).
#include <iterator>

#include "tools/cli/tuning_flag.h"

namespace switchopt {
namespace {

// A field of TrialOptions by its path, e.g. OPTION(problem.margins.self_m).
#define OPTION(member) [](TrialOptions& o) -> auto& { return o.member; }

TuningFlag Int(const char* name, OptionField<int> f, long lo, long hi, const char* metavar, const char* help) {
  return {name, "", IntField{f, lo, hi}, metavar, help};
}
TuningFlag Seed(const char* name, OptionField<uint64_t> f, long lo, long hi, const char* metavar, const char* help) {
  return {name, "", SeedField{f, lo, hi}, metavar, help};
}
TuningFlag Real(const char* name, OptionField<double> f, double lo, double hi, const char* metavar, const char* help) {
  return {name, "", RealField{f, lo, hi}, metavar, help};
}
TuningFlag Text(const char* name, OptionField<std::string> f, const char* choices, const char* help) {
  return {name, "", TextField{f}, choices, help};
}
TuningFlag Switch(const char* name, OptionField<bool> f, const char* help) {
  return {name, "", SwitchField{f}, "0|1", help};
}
TuningFlag SpeedOnly(TuningFlag flag) {
  flag.changes_results = false;
  return flag;
}

// Appends `flags` to `table` as the help section `group`.
void AddGroup(const char* group, std::vector<TuningFlag> flags, std::vector<TuningFlag>* table) {
  for (TuningFlag& f : flags) f.group = group;
  table->insert(table->end(), std::make_move_iterator(flags.begin()), std::make_move_iterator(flags.end()));
}

std::vector<TuningFlag> BuildTable() {
  std::vector<TuningFlag> t;
  AddGroup("trial", {
      Text("arm", OPTION(arm), "right|left|both", "arms to plan with; both: as --arm-rule says"),
      Text("arm-rule", OPTION(arm_rule), "ranked|all",
           "both arms: ranked = nearer arm first, the other only if its answer is not enough; all = both, the better kept"),
      Real("arm-enough-merit", OPTION(arm_enough_merit), 0.0, 1e9, "M",
           "ranked: the first arm's success is enough at a best merit of at most this"),
      Int("grasps", OPTION(grasps), 1, 5000, "K", "grasp candidates per object (paper: 300)"),
      Seed("grasp-seed", OPTION(grasp_seed), 0, 1L << 62, "N", "seed of the object's grasp set"),
      SpeedOnly(Int("threads", OPTION(threads), 0, 256, "T", "threads for candidate evaluation and IK; 0 = all cores")),
      Real("success-merit", OPTION(success_merit), 1e-9, 1e9, "M", "success: merit (eq. 7) at most this (paper §III-D)"),
      Int("repair-rounds", OPTION(repair_rounds), 0, 100, "R", "path repairs of colliding straight segments, at most"),
  }, &t);
  AddGroup("problem", {
      Int("waypoints", OPTION(problem.num_waypoints), 4, 500, "N", "waypoints N, the fixed start included"),
      Int("standoff-from-end", OPTION(problem.standoff_from_end), 2, 498, "S", "waypoints from the standoff to the grasp, both included"),
      Real("standoff-m", OPTION(standoff_m), 0.0, 0.5, "D", "standoff distance along the approach axis, m"),
      Real("w-velocity", OPTION(problem.w_velocity), 0.0, 1e6, "W", "eq. 3 joint velocity weight, per rad^2"),
      Real("w-cartesian-pos", OPTION(problem.w_cartesian_pos), 0.0, 1e6, "W", "eq. 4 Cartesian smoothness weight, position, per m^2"),
      Real("w-cartesian-rot", OPTION(problem.w_cartesian_rot), 0.0, 1e6, "W", "eq. 4 Cartesian smoothness weight, orientation, per rad^2"),
      Real("w-goal-pos", OPTION(problem.w_goal_pos), 0.0, 1e6, "W", "eq. 5 grasp position weight, per m^2"),
      Real("w-goal-rot", OPTION(problem.w_goal_rot), 0.0, 1e6, "W", "eq. 5 grasp orientation weight, per rad^2"),
      Real("w-standoff-pos", OPTION(problem.w_standoff_pos), 0.0, 1e6, "W", "eq. 6 standoff position weight, per m^2"),
      Real("w-standoff-rot", OPTION(problem.w_standoff_rot), 0.0, 1e6, "W", "eq. 6 standoff orientation weight, per rad^2"),
      Real("margin-env", OPTION(problem.margins.environment_m), 0.0, 0.2, "M", "clearance of the arm links to table, floor and objects, m"),
      Real("margin-self", OPTION(problem.margins.self_m), 0.0, 0.2, "M", "clearance of the robot to itself, m"),
      Real("margin-gripper-env", OPTION(problem.margins.gripper_environment_m), 0.0, 0.2, "M", "clearance of palm and fingers to table and other objects, m"),
      Real("margin-gripper-final", OPTION(problem.margins.gripper_final_approach_m), 0.0, 0.2, "M", "the same from the standoff to the grasp, m"),
      Real("margin-target", OPTION(problem.margins.gripper_target_m), 0.0, 0.2, "M", "clearance of palm and fingers to the target object, m"),
      Real("query-distance", OPTION(problem.query_distance_m), 0.001, 0.3, "D", "pairs farther apart are not linearized, m"),
  }, &t);
  AddGroup("SQP", {
      Real("trust-box", OPTION(sqp.initial_trust_box), 1e-6, 10.0, "B", "initial L-infinity trust box on the step, rad (torso, fingers: m)"),
      Real("penalty", OPTION(sqp.initial_penalty), 1e-6, 1e9, "P", "initial constraint penalty, per m^2"),
      Int("max-steps", OPTION(sqp.max_steps), 1, 100000, "N", "SQP steps of one solve, at most"),
      Int("stagnation-window", OPTION(sqp.stagnation_window), 1, 10000, "N", "stagnation: steps over which the best merit must improve"),
      Real("stagnation-rel", OPTION(sqp.stagnation_rel), 0.0, 1.0, "R", "stagnation: improvement below this fraction of the best merit"),
      Int("subproblem-iterations", OPTION(sqp.subproblem_iterations), 1, 1000, "N", "Ceres LM iterations per subproblem"),
      Real("subproblem-radius", OPTION(sqp.subproblem_initial_radius), 1e-6, 1e16, "R", "Ceres LM's initial trust-region radius per subproblem"),
      Switch("subproblem-warm-radius", OPTION(sqp.subproblem_warm_radius), "1: each subproblem starts Ceres LM at the previous one's final radius when larger than --subproblem-radius; 0: always at --subproblem-radius"),
      Real("subproblem-ftol", OPTION(sqp.subproblem_function_tolerance), 0.0, 0.999, "F", "Ceres LM stops once an iteration lowers the subproblem's cost by less than this fraction"),
      Text("subproblem-line-search", OPTION(sqp.subproblem_line_search), "bisection|quadratic|cubic", "Ceres' line search after each LM step"),
      Int("subproblem-line-search-iterations", OPTION(sqp.subproblem_line_search_iterations), 0, 100, "N", "most trial steps of that line search (0: none)"),
  }, &t);
  AddGroup("SwitchOpt", {
      Real("lambda-sw", OPTION(switchopt.lambda_sw), 0.0, 1e6, "L", "eq. 11 switching cost per editable fraction s_t / N, merit units"),
      Int("w-slope", OPTION(switchopt.w_slope), 2, 10000, "N", "iterations in the log-merit slope fit"),
      Real("epsilon-explore", OPTION(switchopt.epsilon_explore), 0.0, 1.0, "P", "probability of taking the best alternative anyway"),
      Int("n-it", OPTION(switchopt.n_it), 1, 100000, "N", "iteration budget N_it, SQP steps"),
      Real("tau-abs", OPTION(switchopt.tau_abs), 0.0, 1e6, "T", "hysteresis M_thresh = max(tau_abs, tau_rel * M_stay), merit units"),
      Real("tau-rel", OPTION(switchopt.tau_rel), 0.0, 1e6, "R", "hysteresis, fraction of M_stay"),
      Int("horizon-min", OPTION(switchopt.horizon_min), 1, 10000, "H", "prediction horizon H at least, iterations"),
      Int("horizon-max", OPTION(switchopt.horizon_max), 1, 10000, "H", "prediction horizon H at most, iterations"),
      Real("rho-tail", OPTION(switchopt.rho_tail), 0.0, 1e6, "R", "eq. 12 tail deviation penalty, merit per rad"),
      Real("rho-ik", OPTION(switchopt.rho_ik), 0.0, 1e6, "R", "eq. 12 IK jump penalty, merit per rad"),
      Real("b-cold-initial", OPTION(switchopt.b_cold_initial), -100.0, 0.0, "B", "log-merit slope before w-slope steps measure it, per iteration"),
      Int("refine-max-steps", OPTION(switchopt.refine_max_steps), 0, 100000, "N", "SQP steps of the final refinement, at most"),
      Switch("stop-when-settled", OPTION(switchopt.stop_when_settled), "1: end before N_it once settled; 0: the paper's fixed budget"),
  }, &t);
  AddGroup("OMPL", {
      Real("ompl-time", OPTION(ompl.goal_set_time_s), 1e-3, 3600.0, "S", "goal-set RRTConnect time (--method ompl), s"),
      Real("ompl-candidate-time", OPTION(ompl.candidate_time_s), 1e-3, 3600.0, "S", "RRTConnect time per candidate (--method ompl-sequential), s"),
      Real("ompl-total-time", OPTION(ompl.total_time_s), 1e-3, 3600.0, "S", "ompl-sequential's whole loop at most, s"),
      Real("ompl-optimal-time", OPTION(ompl.optimal_time_s), 1e-3, 3600.0, "S", "ABIT* time, all of it used (--method ompl-optimal), s"),
      Real("ompl-simplify-time", OPTION(ompl.simplify_time_s), 1e-3, 3600.0, "S", "path simplification at most, s"),
      Real("ompl-padding", OPTION(ompl.padding_m), 0.0, 0.05, "P", "peers' validity: every pair at least this far apart (0: no penetration), m"),
      Real("ompl-cartesian-step", OPTION(ompl.cartesian_step_m), 1e-4, 0.1, "D", "ompl-sequential's Cartesian approach step, m"),
      Real("ompl-approach-fraction", OPTION(ompl.min_approach_fraction), 1e-3, 1.0, "F", "ompl-sequential accepts an approach this much feasible"),
  }, &t);
  AddGroup("sequence physics (switchopt sequence only; README \"SceneReplica's pick-and-place sequences\")", {
      Real("grip-force", OPTION(pick_and_place.execution.close_force_n), 0.1, 16.0, "F",
           "squeeze force limit per finger, N (URDF effort 16; SceneReplica closes the Fetch's with its maximum)"),
      Real("contact-timeconst-steps", OPTION(pick_and_place.execution.contact_timeconst_steps), 0.0, 1000.0, "K",
           "every contact's time constant in physics timesteps (0 = MuJoCo's 0.02 s, else >= 2; smaller is stiffer)"),
      Real("friction-impratio", OPTION(pick_and_place.execution.friction_impratio), 1.0, 1000.0, "R",
           "friction impedance ratio (MuJoCo's impratio; larger: less creep of a held object through the pads)"),
      Real("max-contact-depth", OPTION(pick_and_place.execution.max_contact_depth_m), 0.0, 1.0, "D",
           "contacts deeper than this are dropped as MuJoCo's collision error, m (0: keep all)"),
      Real("final-approach-distance", OPTION(pick_and_place.execution.final_approach_distance_m), 0.0, 1.0, "D",
           "the approach's tail with the grasping frame this near its grasp position runs slower, m (0: off)"),
      Real("final-approach-speed", OPTION(pick_and_place.execution.final_approach_speed), 1e-3, 1.0, "S",
           "that final approach: fraction of the approach's velocity and acceleration limits"),
      Switch("open-before-final-approach", OPTION(pick_and_place.execution.open_before_final_approach),
             "1: where the plan's fingers sweep into something, they open at the final approach's first waypoint before the arm moves in; 0: as the plan opens them"),
      Real("lift-height", OPTION(pick_and_place.execution.lift_height_m), 0.01, 0.5, "H", "lift of the grasping frame, m (SceneReplica: 0.25)"),
      Real("drop-off-x", OPTION(pick_and_place.drop_off_x_m), 0.0, 2.0, "X", "carry target: world x of the grasping frame, m (SceneReplica: 0.78)"),
      Real("swing-deg", OPTION(pick_and_place.swing_deg), 1e-3, 120.0, "A", "shoulder swing outward from straight ahead, deg (SceneReplica: 60)"),
      Int("carry-steps", OPTION(pick_and_place.carry_steps), 1, 1000, "N", "Cartesian waypoints of the carry"),
      Real("carry-reach-tolerance", OPTION(pick_and_place.carry_reach_tolerance_m), 1e-4, 1.0, "D",
           "the carry ends at its last waypoint reached within this (position + 0.1 m x orientation error), m"),
      Real("carry-velocity-scale", OPTION(pick_and_place.carry_velocity_scale), 1e-3, 1.0, "S",
           "carry and swing: fraction of the URDF velocity limits"),
      Real("carry-acceleration", OPTION(pick_and_place.carry_max_acceleration), 1e-3, 100.0, "A",
           "carry and swing: joint acceleration bound, rad/s^2"),
      Real("release-open-s", OPTION(pick_and_place.release_open_s), 1e-3, 10.0, "T", "finger ramp to fully open at the drop-off, s"),
      Real("release-retreat", OPTION(pick_and_place.release_retreat_m), 0.0, 0.3, "D",
           "after opening, the gripper backs off this far along its approach axis, m"),
      Real("release-tilt-deg", OPTION(pick_and_place.release_tilt_deg), 0.0, 90.0, "A",
           "after opening, the hand's approach axis turns this far toward straight down before the retreat, deg"),
      Real("release-roll-deg", OPTION(pick_and_place.release_roll_deg), 0.0, 90.0, "A",
           "after opening, the hand rolls about its approach axis (at most this far) until its closing axis is horizontal, deg"),
      Real("release-settle-s", OPTION(pick_and_place.release_settle_s), 0.2, 60.0, "T", "settling after the release, s"),
      Switch("sparse-jacobian", OPTION(pick_and_place.execution.sparse_jacobian),
             "1: physics on sparse Jacobians (~0.8x CPU, other round-off); 0: MuJoCo's dense choice"),
  }, &t);
  return t;
}

#undef OPTION

}  // namespace

const std::vector<TuningFlag>& TuningFlagTable() {
  static const std::vector<TuningFlag> table = BuildTable();
  return table;
}

}  // namespace switchopt
