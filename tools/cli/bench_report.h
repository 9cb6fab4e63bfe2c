// Aggregation of benchmark results into the layout of paper Table I (§III-D metrics): per method, best
// merit, time to best and time to finish as mean ± std, success rate; over all trials, per scene and per
// (scene, object).
//
// Every recorded trial counts: the success rate is over all trials of a row. Trials that produced no plan
// (their object had no reachable grasp, or the trial threw: "failure" in the line) are failures with
// their own columns, and have no merit or time, so the merit and time statistics are over the others.
// success_rate_planned is the success rate over trials that produced a plan, for reference.
// std is the sample standard deviation (n - 1; 0 for a single trial).
#pragma once

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <vector>

#include "planner/trial_data/trial_result.h"

namespace switchopt {

struct TrialSummary {
  std::string key;
  std::string scene;      // TrialResult::SceneLabel(): the shipped id ("10") or the scene file's name
  std::string object, method;
  long seed = 0;
  bool no_grasp = false;  // the trial could not run: no holdable grasp, or none passed IK
  bool error = false;     // the trial threw (its message is the line's "error")
  std::string reason;     // the line's "error" message (the geometric reason when no grasp is holdable)
  double best_merit = 0, time_to_best_ms = 0, time_to_finish_ms = 0;
  bool success = false;
  int initial_target = -1;
  std::string arm;                // the arm of the answer ("right" for results without the field)
  std::vector<ArmSummary> arms;   // each arm's own outcome (empty for results without the field)
  int lifted = -1;                // -1: not executed (bench without --execute); else 1 if lifted in physics
  double joint_path_length = 0, cartesian_path_length_m = 0, max_joint_jerk = 0;  // NaN in old results
  double joint_turning_rad = 0;  // NaN in results before it
};

// From one results.jsonl line; throws std::runtime_error naming a missing or malformed field.
TrialSummary SummaryFromJson(const nlohmann::json& line);
// The same from the line's result already read (TrialResultFromJson(line)) and the line's own fields.
TrialSummary SummaryFromResult(const nlohmann::json& line, const TrialResult& r);

struct Stat {
  double mean = 0, std = 0, median = 0;  // NaN when there are no values
  int n = 0;
};
Stat Describe(std::vector<double> values);

struct MethodRow {
  std::string group;   // "all", "arm:right", "arm:left", "scene:10", "scene:10/object:035_power_drill"
  std::string method;  // CLI name
  int trials = 0;      // recorded trials, no-grasp ones included
  int no_grasp = 0;
  int errors = 0;
  Stat best_merit, time_to_best_ms, time_to_finish_ms;  // over trials - no_grasp - errors
  Stat joint_path_length, cartesian_path_length_m, max_joint_jerk, joint_turning_rad;  // same trials, NaN values left out
  double success_rate_planned = 0;  // successes / (trials - no_grasp - errors); NaN when that is 0
  double success_rate_all = 0;      // successes / trials: Table I's success rate
  int executed = 0, lifted = 0;  // trials executed in physics (bench --execute), and those that lifted the object
};

// Rows for "all", then each arm on its own (from the trials' per-arm outcomes: what planning with only
// that arm gave), then each scene, then each (scene, object); within a group, methods in Table I order.
std::vector<MethodRow> Aggregate(const std::vector<TrialSummary>& trials);

// (scene, object, seed, arm of the answer) groups whose methods did not all start from the same initial
// target (the protocol requires they do: each arm's initial target is its first reachable candidate of the
// seeded order, whatever the method); each as "scene/object/seed/arm".
std::vector<std::string> InitialTargetMismatches(const std::vector<TrialSummary>& trials);

// Keys "scene/object/method/seed" of the grid the trials span (observed (scene, object) pairs x methods x
// seeds) that have no trial.
std::vector<std::string> MissingKeys(const std::vector<TrialSummary>& trials);

// Cells (scene, object, method) of the observed scenes x objects x methods with fewer than `min_trials`
// recorded trials, each as "scene/object/method: n".
std::vector<std::string> ShortCells(const std::vector<TrialSummary>& trials, int min_trials);

// (scene, object) pairs with trials that had no reachable grasp, each as "scene/object: n trials: <first
// recorded reason>".
std::vector<std::string> NoGraspPairs(const std::vector<TrialSummary>& trials);

// Table I's row order of methods (CLI names); methods it does not know sort after these, by name.
bool MethodBefore(const std::string& a, const std::string& b);

// A table cell: v with `decimals` decimals, "–" for NaN (no value).
std::string Fixed(double v, int decimals);

// Table I's name of a method ("SwitchOpt (ours)"); the CLI name for unknown ones.
std::string MethodDisplayName(const std::string& method);

struct ReportInput {
  std::vector<TrialSummary> trials;
  int skipped_lines = 0;  // torn or malformed lines of results.jsonl
  int duplicates = 0;     // later lines for an already-read key (ignored)
  std::set<std::string> tunings;  // the "tuning" flags of the lines; more than one means mixed experiments
  std::set<std::string> code_versions;      // "code_version" of the lines ("(not recorded)" for old lines)
  std::set<std::string> data_fingerprints;  // "data_fingerprint" of the lines, likewise
};
// Reads DIR/results.jsonl, keeping the first line of each key.
ReportInput ReadReportInput(const std::string& results_path);

std::string TableMarkdown(const ReportInput& input, const std::vector<MethodRow>& rows);
std::string TableCsv(const std::vector<MethodRow>& rows);

}  // namespace switchopt
