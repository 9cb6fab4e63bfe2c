#include "tools/cli/time_split.h"

#include <algorithm>
#include <map>

#include "planner/trial/arm_schedule.h"

namespace switchopt {

std::vector<TimeSplitRow> TimeSplit(const std::vector<TrialSummary>& trials) {
  std::map<std::string, TimeSplitRow> by_method;
  for (const TrialSummary& t : trials)
    for (const ArmSummary& a : t.arms) {
      if (a.status != kArmPlanned) continue;
      TimeSplitRow& row = by_method[t.method];
      const SqpStatistics& s = a.solve.statistics;
      ++row.arms;
      row.finish_ms += a.time_to_finish_ms;
      row.ik_ms += a.ik_ms;
      row.subproblem_ms += s.subproblem_ms;
      row.evaluate_ms += s.evaluate_ms;
      row.linearize_ms += s.linearize_ms;
      row.sqp_steps += s.steps;
    }
  std::vector<TimeSplitRow> rows;
  for (auto& [method, row] : by_method) {
    row.method = method;
    for (double* v : {&row.finish_ms, &row.ik_ms, &row.subproblem_ms, &row.evaluate_ms, &row.linearize_ms, &row.sqp_steps})
      *v /= row.arms;
    row.rest_ms = row.finish_ms - row.ik_ms - row.subproblem_ms - row.evaluate_ms - row.linearize_ms;
    rows.push_back(row);
  }
  std::sort(rows.begin(), rows.end(), [](const TimeSplitRow& a, const TimeSplitRow& b) { return MethodBefore(a.method, b.method); });
  return rows;
}

std::string TimeSplitMarkdown(const std::vector<TimeSplitRow>& rows) {
  if (rows.empty()) return "";
  std::string out =
      "## Where the time goes\n\n"
      "Per method, the mean over the arms that planned (each timed from its own start; arms the arm rule did not "
      "need, without a reachable grasp, or that threw are left out) of the time to finish and its parts: grasp IK "
      "(every method's), Ceres subproblems, exact merit evaluations and linearization (the SQP's), and the rest "
      "(SwitchOpt's candidate scoring beyond IK, the OMPL peers' planner and validity checks, set-up). Means, so "
      "the parts add up; results written before `ik_ms` count their IK in the rest.\n\n"
      "| Method | Planned arms | Time to finish [ms] | IK [ms] | Ceres [ms] | Exact merits [ms] | Linearization [ms] | "
      "Rest [ms] | SQP steps |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const TimeSplitRow& r : rows)
    out += "| " + MethodDisplayName(r.method) + " (`" + r.method + "`) | " + std::to_string(r.arms) + " | " +
           Fixed(r.finish_ms, 1) + " | " + Fixed(r.ik_ms, 1) + " | " + Fixed(r.subproblem_ms, 1) + " | " +
           Fixed(r.evaluate_ms, 1) + " | " + Fixed(r.linearize_ms, 1) + " | " + Fixed(r.rest_ms, 1) + " | " +
           Fixed(r.sqp_steps, 1) + " |\n";
  return out + "\n";
}

}  // namespace switchopt
