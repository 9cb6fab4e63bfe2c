// TrialResult: everything one trial produced, as plain data. Serialized to JSON in one place
// (trial_result_json.cc); the CLI, the bench and the report all read and write it through that.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/trajopt/sqp_statistics.h"
#include "planner/trajopt/trajectory.h"

namespace switchopt {

struct SwitchRecord {
  int iteration = 0;
  int from = -1, to = -1;   // grasp candidate indices
  std::string kind;         // "decision" (predicted to pay off) or "exploration" (epsilon draw) or "restart"
};

// One row of merit.csv: the state after one SQP step.
struct IterationRecord {
  int iteration = 0;        // global SQP step count within the trial (1-based)
  double wall_ms = 0;       // since the start of the trial (IK included)
  double merit = 0, cost = 0, violation = 0;  // eq. 7, J, ||g||_2
  int target = -1;
};

// Outcome of executing the final trajectory in MuJoCo physics (sim/executor.h); absent with --no-execute.
struct ExecutionSummary {
  bool success = false;
  bool collision = false;
  std::vector<std::string> collisions;
  double max_joint_tracking_error = 0;
  double max_cartesian_tracking_error_m = 0;
  int finger_object_contacts_after_close = 0;
  double object_height_gain_m = 0;
  bool object_between_fingers = false;
  double sim_time_s = 0, wall_time_s = 0, real_time_factor = 0;
};

// The SQP's account of a trial, in the spirit of Ceres' Solver::Summary: every SQP step the trial took
// (the strategy's, SwitchOpt's final refinement, path repair), of the arm whose answer was kept.
struct SolveRecord {
  // The trial's last SQP solve (SqpSolver::SolveUntilStagnation): "converged", "stagnation" or
  // "max_steps"; "" when none ran (the OMPL peers). A strategy's own stopping rule is TrialResult::termination.
  std::string termination;
  std::string message;       // the reason in words (SolveSummary::message)
  SqpStatistics statistics;  // steps, accepted/rejected steps, subproblem solves and failures, penalty increases, times
};

// One arm's outcome in a trial that planned with one or both arms (planner/trial/arm_trial.h): the same
// account the trial gives of its kept arm, for every arm.
struct ArmSummary {
  std::string arm;                  // "right" or "left"
  // What became of the arm (planner/trial/arm_schedule.h): "planned" (its method ran to its own end),
  // "no_reachable_grasp", "error" (it threw: `error` says what), "not_needed" (the arm rule did not need
  // its answer: the arm ranked before it had an answer good enough; it never started, was stopped, or finished beside that
  // arm). Only a "planned" arm has an answer; a "not_needed" one counts as no answer of that arm, neither a
  // success nor a failure, and report's per-arm tables leave it out. "" when read from a result written
  // before the field.
  std::string status;
  int rank = 0;                     // 0 = first in the arm rule's order (planner/trial/arm_trial.h)
  bool success = false;
  double best_merit = 0;
  double time_to_best_ms = 0;       // from this arm's own start (planner/trial/arm_trial.h)
  double time_to_finish_ms = 0;     // its strategy's end; for an arm without an answer, when it stopped
  int iterations = 0;
  std::string termination;
  int ik_computed = 0;              // candidates whose IK this arm computed
  double ik_ms = 0;                 // wall-clock ms this arm spent computing them (IkCache::ms)
  int decision_points = 0, candidate_evaluations = 0;  // SwitchOpt's candidate scoring (0 for baselines)
  double candidate_eval_ms = 0;
  SolveRecord solve;                // this arm's SQP summary
  std::string error;                // no reachable grasp for this arm, or what it threw
};

// How an OMPL peer's answer was produced (planner/ompl/ompl_strategy.h), so that an answer cut short by a
// budget, or resampled off the polyline the planner checked, can be told from one that was not.
struct OmplRecord {
  std::string planner;              // "RRTConnect" or "ABITstar"
  double padding_m = 0;             // the validity rule's clearance (OmplOptions::padding_m)
  // OMPL's PlannerStatus of the plan the answer came from, else of the last query ("" when no query ran:
  // no goal). E.g. "Exact solution", "Timeout".
  std::string status;
  bool simplify_converged = false;  // the simplifier reached its own fixed point within its budget
  int plans = 0;                    // planner queries made (ompl-sequential: one per candidate tried)
  int path_vertices = 0;            // vertices of the simplified transit (0: no plan)
  double path_cost = 0;             // its joint-space length (rad; OMPL's path-length objective)
  // How the transit became the answer's waypoints 0..standoff (planner/path/path_resample.h): "every_vertex"
  // (the checked polyline itself), "vertex_subset" (a subset of its vertices whose shortcuts were
  // re-validated) or "corner_cut" (equal arc length, re-validated: resample_clear says the verdict).
  std::string resample;
  bool resample_clear = false;      // the answer's transit waypoints pass the validity rule
  // ompl-sequential: the fraction of the Cartesian approach found feasible (SceneReplica accepts >= 0.9).
  double approach_fraction = 0;
};

struct TrialResult {
  int scene = 0;                     // shipped scene id, or kSceneFromFile (-1) for a --scene-file scene
  // The scene's file name (no folder) and the hash of its bytes (models/content_hash.h); the grasp file's
  // name and hash, both "" when the candidates were generated. Results of other files are other results.
  std::string scene_file, scene_hash, grasp_file, grasp_hash;
  std::string arm;                   // the arm of the answer ("right" or "left")
  std::vector<ArmSummary> arms;      // every arm the trial planned with, in the order right, left
  std::string object, method;
  long seed = 0;
  int grasps = 0;                    // candidates in the set (K)
  int reachable_checked = 0;         // candidates whose IK the trial computed
  double ik_ms = 0;                  // wall-clock ms it spent computing them (inside time_to_finish_ms)
  uint64_t grasp_seed = 0;           // with (scene, object, grasps) it regenerates the grasp set
  int initial_target = -1, final_target = -1;
  double final_opening_m = 0;        // finger gap of the final target's grasp (execution opens to it)
  std::vector<Eigen::Vector3d> grasp_positions_world;  // every candidate's grasping-frame position (plan.png)
  double best_merit = 0, final_merit = 0;
  double time_to_best_ms = 0, time_to_finish_ms = 0;
  int iterations = 0;
  std::vector<SwitchRecord> switches;
  bool success = false;              // merit <= threshold and collision-free
  bool collision_free = false;       // waypoints and straight segments between them (<= 1 cm / 2 deg)
  double min_distance_m = 0;         // smallest robot-scene/self distance along the checked path
  std::string first_collision;       // "geomA|geomB at segment i" when not collision-free
  std::string termination;
  int decision_points = 0, candidate_evaluations = 0;  // SwitchOpt's candidate scoring (0 for baselines)
  double candidate_eval_ms = 0;
  SolveRecord solve;                 // the SQP's counters and times; all zero when read from an older result
  // The answer's execution cost (planner/path/path_metrics.h), every method alike; NaN when read from a result
  // written before these fields existed.
  double joint_path_length = 0;        // rad (torso, fingers: m), Euclidean over the planning joints
  double cartesian_path_length_m = 0;  // grasping frame, world frame
  double max_joint_jerk = 0;           // rad/s^3 (m/s^3), the executor's time parameterization
  // Smoothness that does not depend on how finely the path is cut into waypoints (path_metrics.h): the
  // total turning angle of the joint-space polyline (rad; subdividing a segment adds no turn). Absent in
  // results written before it existed.
  std::optional<double> joint_turning_rad;
  std::optional<OmplRecord> ompl;    // the OMPL peers only
  Trajectory trajectory;             // the final (best-restored) trajectory
  Trajectory initial_trajectory;     // the first seed (for plan.png)
  std::vector<IterationRecord> history;
  std::optional<ExecutionSummary> execution;
  std::string error;                 // non-empty when the trial could not run (e.g. no reachable grasp)

  // How reports and summaries name the scene: the shipped id ("10"), or the scene file's name.
  std::string SceneLabel() const { return scene >= 0 ? std::to_string(scene) : scene_file; }
};

}  // namespace switchopt
