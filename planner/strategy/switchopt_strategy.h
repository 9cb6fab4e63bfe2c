// SwitchOpt (paper §II-B, Algorithm 1) and its two ablations, selected by TrialOptions::method:
//   "switchopt"            the full method
//   "switchopt-noexplore"  epsilon_explore = 0
//   "switchopt-fullseed"   every candidate rebuilt from the start (start -> standoff -> grasp), no head reuse
//
// Algorithm 1 itself (RunSwitchOpt) talks to the trial through SwitchOptSteps, so that its rules (when to
// switch, the hysteresis band, the cooldown, b_cold, exploration, the final refinement) can be driven by a
// scripted merit sequence in tests; SwitchOptStrategy runs it on the trial's SQP solver and candidates.
#pragma once

#include <random>
#include <string>

#include "planner/strategy/candidate_evaluator.h"
#include "planner/strategy/strategy.h"

namespace switchopt {

class SwitchOptStrategy : public Strategy {
 public:
  std::string Run(TrialContext& ctx) override;
};

// What Algorithm 1 needs from the trial around it. Candidates are positions in the grasp set.
class SwitchOptSteps {
 public:
  virtual ~SwitchOptSteps() = default;
  // (Re)starts the SQP toward `candidate` at trajectory x (lines 1-3, and line 19 after a switch: goal and
  // standoff on the new target, trust region and penalty reset). Returns the merit (eq. 7) at x.
  virtual double StartOn(int candidate, const Trajectory& x) = 0;
  // One SQP step toward the current target (line 5); its merit is eq. 7 after the step.
  virtual StepResult Step() = 0;
  // The best alternative to `current` by eq. 12 at the current trajectory, with CandidateEvaluator::Best's
  // contract for `cutoff` (+inf: the exact argmin; otherwise an invalid score when no candidate's M_hat is
  // below it). The implementation fills s.q_ik_current (it owns the IK). Called once per decision point.
  virtual CandidateScore BestAlternative(int current, CandidateScoring s, double cutoff) = 0;
  // A switch from candidate `from` to `to`; kind "decision" or "exploration". Called before StartOn(to).
  virtual void OnSwitch(int from, int to, const std::string& kind) = 0;
  // Line 21: restore the best snapshot of the whole run and refine it, at most max_steps SQP steps.
  // `best_target` is the loop's account of that snapshot's candidate: the one on which the lowest merit
  // StartOn or Step returned was reached (the first such, on ties), which need not be the current one.
  virtual void RefineBest(int best_target, int max_steps) = 0;
};

// Algorithm 1 from `initial` (seeded with x0) with options.switchopt (as options.method's ablation
// changes it), options.problem's N and s_min, options.sqp's stagnation rule and options.success_merit;
// exploration draws come from `rng`, one per decision point. Returns the termination: "budget" (N_it
// iterations) or "settled" (SwitchOptOptions::stop_when_settled).
std::string RunSwitchOpt(SwitchOptSteps& steps, const TrialOptions& options, int initial, const Trajectory& x0,
                         std::mt19937_64& rng);

}  // namespace switchopt
