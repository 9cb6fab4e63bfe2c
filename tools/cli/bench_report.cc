#include "tools/cli/bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "models/input_error.h"
#include "planner/trial/arm_schedule.h"
#include "planner/trial_data/trial_result_json.h"
#include "tools/cli/results_file.h"
#include "tools/cli/time_split.h"

namespace switchopt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int MethodRank(const std::string& method) {
  static const std::vector<std::string> order = {"single", "multi", "switchopt-noexplore", "switchopt-fullseed", "switchopt",
                                                 "ompl", "ompl-sequential", "ompl-optimal"};
  const auto it = std::find(order.begin(), order.end(), method);
  return static_cast<int>(it - order.begin());
}

MethodRow Row(const std::string& group, const std::string& method, const std::vector<const TrialSummary*>& trials) {
  MethodRow row;
  row.group = group;
  row.method = method;
  row.trials = static_cast<int>(trials.size());
  std::vector<double> merit, best, finish, joint, cartesian, jerk, turning;
  int successes = 0;
  for (const TrialSummary* t : trials) {
    row.no_grasp += t->no_grasp;
    row.errors += t->error;
    if (t->no_grasp || t->error) continue;
    merit.push_back(t->best_merit);
    best.push_back(t->time_to_best_ms);
    finish.push_back(t->time_to_finish_ms);
    successes += t->success;
    if (t->lifted >= 0) ++row.executed, row.lifted += t->lifted;
    for (auto [value, into] : {std::pair{t->joint_path_length, &joint}, std::pair{t->cartesian_path_length_m, &cartesian},
                               std::pair{t->max_joint_jerk, &jerk}, std::pair{t->joint_turning_rad, &turning}})
      if (!std::isnan(value)) into->push_back(value);
  }
  row.best_merit = Describe(merit);
  row.time_to_best_ms = Describe(best);
  row.time_to_finish_ms = Describe(finish);
  row.joint_path_length = Describe(joint);
  row.cartesian_path_length_m = Describe(cartesian);
  row.max_joint_jerk = Describe(jerk);
  row.joint_turning_rad = Describe(turning);
  const int planned = row.trials - row.no_grasp - row.errors;
  row.success_rate_planned = planned > 0 ? static_cast<double>(successes) / planned : kNaN;
  row.success_rate_all = row.trials > 0 ? static_cast<double>(successes) / row.trials : kNaN;
  return row;
}

// Appends one row per method of the trials that `in_group` selects.
template <typename Pred>
void AddGroup(const std::string& group, const std::vector<TrialSummary>& trials, Pred in_group,
              std::vector<MethodRow>* rows) {
  std::map<std::string, std::vector<const TrialSummary*>> by_method;
  for (const TrialSummary& t : trials)
    if (in_group(t)) by_method[t.method].push_back(&t);
  std::vector<std::string> methods;
  for (const auto& [m, unused] : by_method) methods.push_back(m);
  std::sort(methods.begin(), methods.end(), MethodBefore);
  for (const std::string& m : methods) rows->push_back(Row(group, m, by_method[m]));
}

// One summary per (trial, arm) from the trials' per-arm outcomes, as if the trial had planned with that
// arm alone (no execution: only the kept answer is executed). An arm the arm rule did not need
// (planner/trial/arm_trial.h) has no outcome of its own and is left out.
std::vector<TrialSummary> PerArmTrials(const std::vector<TrialSummary>& trials) {
  std::vector<TrialSummary> out;
  for (const TrialSummary& t : trials)
    for (const ArmSummary& a : t.arms) {
      if (a.status == kArmNotNeeded) continue;
      TrialSummary s = t;
      s.arm = a.arm;
      s.arms.clear();
      // Entries written before `status` had an error only for an arm without a reachable grasp.
      s.no_grasp = a.status == kArmNoReachableGrasp || (a.status.empty() && !a.error.empty());
      s.error = a.status == kArmError;
      s.reason = a.error;
      s.success = a.success && !s.no_grasp && !s.error;
      s.best_merit = a.best_merit;
      s.time_to_best_ms = a.time_to_best_ms;
      s.time_to_finish_ms = a.time_to_finish_ms;
      s.lifted = -1;
      out.push_back(s);
    }
  return out;
}

std::string MeanStd(const Stat& s, int decimals) {
  return s.n == 0 ? "–" : Fixed(s.mean, decimals) + " ± " + Fixed(s.std, decimals);
}

std::string Percent(double v) { return std::isnan(v) ? "–" : Fixed(100 * v, 1) + "%"; }

// "lifted / executed (rate)", or "–" when nothing was executed.
std::string Lifted(const MethodRow& r) {
  if (r.executed == 0) return "–";
  return std::to_string(r.lifted) + " / " + std::to_string(r.executed) + " (" +
         Percent(static_cast<double>(r.lifted) / r.executed) + ")";
}

std::string MarkdownTable(const std::vector<MethodRow>& rows, const std::string& group) {
  std::string out =
      "| Method | Best merit ↓ | Time to best [ms] ↓ | Time to finish [ms] ↓ | Median finish [ms] | Success rate ↑ | "
      "Trials | No reachable grasp | Error | Lifted in physics | Joint path [rad] (median) ↓ | "
      "Frame path [m] (median) ↓ | Max jerk [rad/s³] (median) ↓ | Turning [rad] (median) ↓ |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const MethodRow& r : rows) {
    if (r.group != group) continue;
    out += "| " + MethodDisplayName(r.method) + " (`" + r.method + "`) | " + MeanStd(r.best_merit, 4) + " | " +
           MeanStd(r.time_to_best_ms, 1) + " | " + MeanStd(r.time_to_finish_ms, 1) + " | " +
           Fixed(r.time_to_finish_ms.median, 1) + " | " + Percent(r.success_rate_all) + " | " + std::to_string(r.trials) +
           " | " + std::to_string(r.no_grasp) + " | " + std::to_string(r.errors) + " | " + Lifted(r) + " | " +
           Fixed(r.joint_path_length.median, 2) + " | " + Fixed(r.cartesian_path_length_m.median, 3) + " | " +
           Fixed(r.max_joint_jerk.median, 1) + " | " + Fixed(r.joint_turning_rad.median, 2) + " |\n";
  }
  return out + "\n";
}

std::string GroupTitle(const std::string& group) {
  std::string title = group;
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{{"scene:", "Scene "}, {"/object:", ", "}})
    if (const size_t at = title.find(from); at != std::string::npos) title.replace(at, from.size(), to);
  return title;
}

// Shipped scene ids in numeric order, then scene files by name (TrialSummary::scene).
bool SceneLess(const std::string& a, const std::string& b) {
  const auto is_id = [](const std::string& s) {
    return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (is_id(a) != is_id(b)) return is_id(a);
  if (is_id(a) && a.size() != b.size()) return a.size() < b.size();
  return a < b;
}

struct SceneLabelLess {
  bool operator()(const std::string& a, const std::string& b) const { return SceneLess(a, b); }
};

struct CellLess {
  bool operator()(const std::pair<std::string, std::string>& a, const std::pair<std::string, std::string>& b) const {
    if (a.first != b.first) return SceneLess(a.first, b.first);
    return a.second < b.second;
  }
};

std::string Csv(double v) {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

bool MethodBefore(const std::string& a, const std::string& b) {
  return std::make_tuple(MethodRank(a), a) < std::make_tuple(MethodRank(b), b);
}

std::string Fixed(double v, int decimals) {
  if (std::isnan(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

TrialSummary SummaryFromJson(const nlohmann::json& line) { return SummaryFromResult(line, TrialResultFromJson(line)); }

TrialSummary SummaryFromResult(const nlohmann::json& line, const TrialResult& r) {
  TrialSummary s;
  s.key = line.at("key").get<std::string>();
  s.scene = r.SceneLabel();
  s.object = r.object;
  s.method = r.method;
  s.seed = r.seed;
  // Lines written before "failure" existed had "error" only for objects without a reachable grasp.
  const std::string failure = line.value("failure", r.error.empty() ? "" : "no_reachable_grasp");
  s.no_grasp = failure == "no_reachable_grasp";
  s.error = !failure.empty() && !s.no_grasp;
  s.reason = r.error;
  s.best_merit = r.best_merit;
  s.time_to_best_ms = r.time_to_best_ms;
  s.time_to_finish_ms = r.time_to_finish_ms;
  s.success = r.success && failure.empty();
  s.initial_target = r.initial_target;
  s.arm = r.arm;
  s.arms = r.arms;
  if (r.execution && !s.no_grasp) s.lifted = r.execution->success ? 1 : 0;
  s.joint_path_length = r.joint_path_length;
  s.cartesian_path_length_m = r.cartesian_path_length_m;
  s.max_joint_jerk = r.max_joint_jerk;
  s.joint_turning_rad = r.joint_turning_rad.value_or(kNaN);
  return s;
}

Stat Describe(std::vector<double> v) {
  Stat s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return {kNaN, kNaN, kNaN, 0};
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / s.n;
  double sq = 0;
  for (double x : v) sq += (x - s.mean) * (x - s.mean);
  s.std = s.n > 1 ? std::sqrt(sq / (s.n - 1)) : 0.0;
  std::sort(v.begin(), v.end());
  s.median = s.n % 2 ? v[s.n / 2] : 0.5 * (v[s.n / 2 - 1] + v[s.n / 2]);
  return s;
}

std::vector<MethodRow> Aggregate(const std::vector<TrialSummary>& trials) {
  std::vector<MethodRow> rows;
  AddGroup("all", trials, [](const TrialSummary&) { return true; }, &rows);
  const std::vector<TrialSummary> per_arm = PerArmTrials(trials);
  for (const char* arm : {"right", "left"})
    AddGroup(std::string("arm:") + arm, per_arm, [&](const TrialSummary& t) { return t.arm == arm; }, &rows);
  std::set<std::string, SceneLabelLess> scenes;
  std::set<std::pair<std::string, std::string>, CellLess> cells;
  for (const TrialSummary& t : trials) scenes.insert(t.scene), cells.insert({t.scene, t.object});
  for (const std::string& scene : scenes)
    AddGroup("scene:" + scene, trials, [&](const TrialSummary& t) { return t.scene == scene; }, &rows);
  for (const auto& [scene, object] : cells)
    AddGroup("scene:" + scene + "/object:" + object, trials,
             [&](const TrialSummary& t) { return t.scene == scene && t.object == object; }, &rows);
  return rows;
}

std::vector<std::string> InitialTargetMismatches(const std::vector<TrialSummary>& trials) {
  std::map<std::string, std::set<int>> targets;
  for (const TrialSummary& t : trials)
    if (!t.no_grasp && !t.error)  // per arm: each arm starts from its own first reachable candidate
      targets[t.scene + "/" + t.object + "/" + std::to_string(t.seed) + "/" + t.arm].insert(t.initial_target);
  std::vector<std::string> out;
  for (const auto& [key, set] : targets)
    if (set.size() > 1) out.push_back(key);
  return out;
}

std::vector<std::string> MissingKeys(const std::vector<TrialSummary>& trials) {
  std::set<std::pair<std::string, std::string>, CellLess> objects;
  std::set<std::string> methods, keys;
  std::set<long> seeds;
  for (const TrialSummary& t : trials) {
    objects.insert({t.scene, t.object});
    methods.insert(t.method);
    seeds.insert(t.seed);
    keys.insert(t.key);
  }
  std::vector<std::string> out;
  for (const auto& [scene, object] : objects)
    for (const std::string& m : methods)
      for (long seed : seeds) {
        const std::string key = scene + "/" + object + "/" + m + "/" + std::to_string(seed);
        if (!keys.count(key)) out.push_back(key);
      }
  return out;
}

std::vector<std::string> ShortCells(const std::vector<TrialSummary>& trials, int min_trials) {
  std::set<std::pair<std::string, std::string>, CellLess> objects;
  std::set<std::string> methods;
  std::map<std::string, int> count;
  for (const TrialSummary& t : trials) {
    objects.insert({t.scene, t.object});
    methods.insert(t.method);
    ++count[t.scene + "/" + t.object + "/" + t.method];
  }
  std::vector<std::string> out;
  for (const auto& [scene, object] : objects)
    for (const std::string& m : methods) {
      const std::string cell = scene + "/" + object + "/" + m;
      if (count[cell] < min_trials) out.push_back(cell + ": " + std::to_string(count[cell]));
    }
  return out;
}

std::vector<std::string> NoGraspPairs(const std::vector<TrialSummary>& trials) {
  std::map<std::pair<std::string, std::string>, std::pair<int, std::string>, CellLess> pairs;  // count, first reason
  for (const TrialSummary& t : trials) {
    if (!t.no_grasp) continue;
    auto& [n, why] = pairs[{t.scene, t.object}];
    if (n++ == 0) why = t.reason;
  }
  std::vector<std::string> out;
  for (const auto& [pair, v] : pairs)
    out.push_back(pair.first + "/" + pair.second + ": " + std::to_string(v.first) + " trials: " + v.second);
  return out;
}

std::string MethodDisplayName(const std::string& method) {
  static const std::map<std::string, std::string> names = {{"single", "Single-Goal TrajOpt"},
                                                           {"multi", "Multi-Goal TrajOpt"},
                                                           {"switchopt-noexplore", "SwitchOpt without Exploration"},
                                                           {"switchopt-fullseed", "SwitchOpt with Full-Seed Reconstruction"},
                                                           {"switchopt", "SwitchOpt (ours)"},
                                                           {"ompl", "OMPL RRTConnect, goal set"},
                                                           {"ompl-sequential", "OMPL RRTConnect + Cartesian approach, one grasp at a time (SceneReplica)"},
                                                           {"ompl-optimal", "OMPL ABIT*, goal set, path length"}};
  const auto it = names.find(method);
  return it == names.end() ? method : it->second;
}

ReportInput ReadReportInput(const std::string& results_path) {
  ReportInput in;
  std::set<std::string> seen;
  in.skipped_lines = ForEachResult(results_path, [&](const nlohmann::json& line, int number) {
    if (!seen.insert(line["key"].get<std::string>()).second) {
      ++in.duplicates;
      return;
    }
    try {
      in.trials.push_back(SummaryFromJson(line));
    } catch (const std::runtime_error& e) {  // a line with a key but not a whole result: bad input
      throw InputError(results_path + " line " + std::to_string(number) + ": " + e.what());
    }
    in.tunings.insert(line.value("tuning", ""));
    in.code_versions.insert(line.value("code_version", "(not recorded)"));
    in.data_fingerprints.insert(line.value("data_fingerprint", "(not recorded)"));
  }, /*warn=*/false);  // the report warns once, and only if it writes its tables
  return in;
}

std::string TableMarkdown(const ReportInput& input, const std::vector<MethodRow>& rows) {
  int no_grasp = 0, errors = 0;
  for (const TrialSummary& t : input.trials) no_grasp += t.no_grasp, errors += t.error;
  std::ostringstream out;
  out << "# SwitchOpt benchmark (layout of paper Table I)\n\n"
      << input.trials.size() << " trials read (" << no_grasp << " with no reachable grasp, " << errors
      << " that failed with an error, " << input.skipped_lines << " torn/malformed lines skipped, " << input.duplicates
      << " duplicate lines ignored).\n"
      << "The success rate is over all trials; trials with no reachable grasp and trials that failed with an error "
         "count as failures and have their own columns. Merit and times are mean ± sample std over the trials that "
         "produced a plan (table.csv's success_rate_planned is the success rate over those). Success: best merit ≤ "
         "threshold and collision-free.\n\n";
  for (const std::string& t : input.tunings) out << "Tuning flags: `" << (t.empty() ? "(defaults)" : t) << "`\n\n";
  if (input.tunings.size() > 1) out << "**Warning:** the results come from " << input.tunings.size() << " different tuning flag sets.\n\n";
  for (const std::string& c : input.code_versions) out << "Code version: `" << c << "`\n\n";
  for (const std::string& d : input.data_fingerprints) out << "Data fingerprint: `" << d << "`\n\n";
  if (input.code_versions.size() > 1 || input.data_fingerprints.size() > 1)
    out << "**Warning: mixed code or data:** the results come from " << input.code_versions.size()
        << " code versions and " << input.data_fingerprints.size() << " data fingerprints (bench --allow-mixed-code).\n\n";
  const std::vector<std::string> mismatches = InitialTargetMismatches(input.trials);
  if (!mismatches.empty())
    out << "**Warning:** " << mismatches.size() << " (scene, object, seed, arm) groups whose methods started from different "
        << "initial targets with the same arm, e.g. " << mismatches.front() << ".\n\n";
  out << "## All scenes and objects\n\n" << MarkdownTable(rows, "all");
  std::vector<std::string> scene_groups, object_groups;  // in row order, each once
  for (const MethodRow& r : rows) {
    if (r.group == "all" || r.group.rfind("arm:", 0) == 0) continue;
    auto& groups = r.group.find("/object:") == std::string::npos ? scene_groups : object_groups;
    if (groups.empty() || groups.back() != r.group) groups.push_back(r.group);
  }
  const std::vector<std::string> no_grasp_pairs = NoGraspPairs(input.trials);
  if (!no_grasp_pairs.empty()) {
    out << "## Pairs without a reachable grasp\n\n";
    for (const std::string& p : no_grasp_pairs) out << "- " << p << "\n";
    out << "\n";
  }
  out << TimeSplitMarkdown(TimeSplit(input.trials));
  out << "## Per arm\n\nEach arm's own outcome in the same trials: what planning with that arm alone gave, timed from "
         "that arm's own start. The table above keeps the arm rule's answer of each trial; trials that failed "
         "before either arm planned (no holdable grasp at all, errors) are counted there only, and so is an arm "
         "the rule did not need (`--arm-rule ranked`: the other arm, ranked first, succeeded), so with that rule "
         "each table holds the trials its arm ran in.\n\n";
  for (const char* arm : {"arm:right", "arm:left"}) out << "### " << arm + 4 << " arm\n\n" << MarkdownTable(rows, arm);
  out << "## Per scene\n\n";
  for (const std::string& g : scene_groups) out << "### " << GroupTitle(g) << "\n\n" << MarkdownTable(rows, g);
  out << "## Per object\n\n";
  for (const std::string& g : object_groups) out << "### " << GroupTitle(g) << "\n\n" << MarkdownTable(rows, g);
  return out.str();
}

std::string TableCsv(const std::vector<MethodRow>& rows) {
  std::string out =
      "group,method,trials,no_grasp,best_merit_mean,best_merit_std,best_merit_median,time_to_best_ms_mean,"
      "time_to_best_ms_std,time_to_best_ms_median,time_to_finish_ms_mean,time_to_finish_ms_std,"
      "time_to_finish_ms_median,errors,success_rate_planned,success_rate_all,executed,lifted,"
      "joint_path_length_mean,joint_path_length_std,joint_path_length_median,cartesian_path_length_m_mean,"
      "cartesian_path_length_m_std,cartesian_path_length_m_median,max_joint_jerk_mean,max_joint_jerk_std,"
      "max_joint_jerk_median,joint_turning_rad_mean,joint_turning_rad_std,joint_turning_rad_median\n";
  for (const MethodRow& r : rows) {
    out += r.group + "," + r.method + "," + std::to_string(r.trials) + "," + std::to_string(r.no_grasp);
    for (const Stat* s : {&r.best_merit, &r.time_to_best_ms, &r.time_to_finish_ms})
      out += "," + Csv(s->mean) + "," + Csv(s->std) + "," + Csv(s->median);
    out += "," + std::to_string(r.errors) + "," + Csv(r.success_rate_planned) + "," + Csv(r.success_rate_all) + "," +
           std::to_string(r.executed) + "," + std::to_string(r.lifted);
    for (const Stat* s : {&r.joint_path_length, &r.cartesian_path_length_m, &r.max_joint_jerk, &r.joint_turning_rad})
      out += "," + Csv(s->mean) + "," + Csv(s->std) + "," + Csv(s->median);
    out += "\n";
  }
  return out;
}

}  // namespace switchopt
