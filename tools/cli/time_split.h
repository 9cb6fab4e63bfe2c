// TimeSplit: where each method's planning time went, for report.md's "Where the time goes": per method,
// the mean over every arm that planned (ArmSummary status "planned", each timed from its own start) of its
// time to finish and of the parts result.json times inside it, so that the parts add up to the whole:
//   IK           grasp IK of the candidates (ArmSummary::ik_ms; every method solves it, none beyond need)
//   Ceres        the SQP's subproblem solves (SolveRecord: subproblem_ms)
//   exact merits the SQP's merit evaluations of trial points (evaluate_ms; the OMPL peers' final check)
//   linearization building the subproblems (linearize_ms)
//   the rest     the time to finish less those: SwitchOpt's candidate scoring beyond its IK, the OMPL
//                peers' sampling planner and validity checks, and every method's set-up
// Times in ms. Arms the arm rule did not need, or that found no reachable grasp or threw, have no answer
// and are left out (the table says how many arms it averages).
#pragma once

#include <string>
#include <vector>

#include "tools/cli/bench_report.h"

namespace switchopt {

struct TimeSplitRow {
  std::string method;
  int arms = 0;  // planned arms averaged
  double finish_ms = 0, ik_ms = 0, subproblem_ms = 0, evaluate_ms = 0, linearize_ms = 0, rest_ms = 0;
  double sqp_steps = 0;  // SolveRecord::statistics.steps, mean per arm
};

// One row per method with a planned arm, in Table I's order.
std::vector<TimeSplitRow> TimeSplit(const std::vector<TrialSummary>& trials);

// The markdown section (heading, one sentence, the table); "" when no arm planned.
std::string TimeSplitMarkdown(const std::vector<TimeSplitRow>& rows);

}  // namespace switchopt
