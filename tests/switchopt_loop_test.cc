// Algorithm 1 (paper §II-B) driven by a scripted solver: SwitchOptSteps with a fake merit sequence and
// fixed candidate scores, so each rule of RunSwitchOpt is pinned without a robot: the decision switch and
// its hysteresis band, the stay prediction, the cooldown, the learning of b_cold, exploration over many
// draws, the editable tail handed to the candidate scoring, settling, and the final refinement.
// Expected values are computed by hand from the paper's equations, not with the rules' own functions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>

#include "planner/strategy/switchopt_strategy.h"

namespace switchopt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A scripted SQP and grasp set. Step() returns merit(candidate, k) for the k-th step since the last start;
// BestAlternative offers candidate (current + 1) with M_hat = m_hat(global step), valid only below the
// cutoff as CandidateEvaluator::Best's contract says (unless honor_cutoff is false, to test the decision
// rule on its own). Every call is recorded.
class ScriptedSteps : public SwitchOptSteps {
 public:
  std::function<double(int candidate, int k)> merit = [](int, int) { return 1.0; };
  std::function<bool(int candidate, int k)> converged = [](int, int) { return false; };
  std::function<double(int step)> m_hat = [](int) { return 10.0; };
  bool honor_cutoff = true;

  struct Decision {
    int step, current;
    CandidateScoring scoring;
    double cutoff;
  };
  struct Switch {
    int step, from, to;
    std::string kind;
  };
  std::vector<Decision> decisions;
  std::vector<Switch> switches;
  std::vector<int> starts;           // candidates started on, in order
  std::vector<Trajectory> start_x;   // the trajectory each start got
  std::vector<std::pair<int, int>> refines;  // (global step at the call, max_steps)
  std::vector<int> refine_targets;           // the target each refinement was asked to restore
  int steps = 0, current = -1, since_start = 0;

  // The trajectory "rebuilt" toward candidate c: one waypoint holding c, so a test can see which one a
  // start was given.
  static Trajectory Rebuilt(int c) { return Trajectory{JointVector::Constant(c)}; }

  double StartOn(int candidate, const Trajectory& x) override {
    current = candidate;
    since_start = 0;
    starts.push_back(candidate);
    start_x.push_back(x);
    return merit(candidate, 0);
  }
  StepResult Step() override {
    ++steps;
    ++since_start;
    StepResult r;
    r.step = since_start;
    r.merit = merit(current, since_start);
    r.converged = converged(current, since_start);
    return r;
  }
  CandidateScore BestAlternative(int cur, CandidateScoring s, double cutoff) override {
    EXPECT_EQ(cur, current);
    decisions.push_back({steps, cur, s, cutoff});
    CandidateScore c;
    c.candidate = cur + 1;
    c.m_hat = m_hat(steps);
    c.x = Rebuilt(c.candidate);
    c.valid = !honor_cutoff || c.m_hat < cutoff;
    return c;
  }
  void OnSwitch(int from, int to, const std::string& kind) override {
    EXPECT_EQ(from, current);
    switches.push_back({steps, from, to, kind});
  }
  void RefineBest(int best_target, int max_steps) override {
    refines.push_back({steps, max_steps});
    refine_targets.push_back(best_target);
  }

  std::vector<int> DecisionSteps() const {
    std::vector<int> out;
    for (const Decision& d : decisions) out.push_back(d.step);
    return out;
  }
};

// The paper's parameters (§III-B) with N = 30, s_min = 6, no exploration and no early stop unless a test
// says otherwise.
TrialOptions Options() {
  TrialOptions o;
  o.method = "switchopt";
  o.switchopt.epsilon_explore = 0.0;
  o.switchopt.stop_when_settled = false;
  return o;
}

std::string RunLoop(ScriptedSteps& steps, const TrialOptions& o, uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  return RunSwitchOpt(steps, o, 0, ScriptedSteps::Rebuilt(0), rng);
}

// Eq. 9 and the horizon by hand for N = 30, N_it = 200, s_min = 6: s_t = max(6, floor(30 - 0.12 t)),
// H = clamp(s_t, 6, 30).
int Horizon(int t) { return std::clamp(std::max(6, static_cast<int>(std::floor(30 - 0.12 * t))), 6, 30); }

TEST(SwitchOptLoop, SwitchesWhenTheBestAlternativeBeatsStayingAndRestartsOnItsTrajectory) {
  ScriptedSteps steps;                              // flat merit 1: M_stay = 1, M_thresh = 8e-3
  steps.m_hat = [](int) { return 0.5; };
  EXPECT_EQ(RunLoop(steps, Options()), "budget");
  ASSERT_FALSE(steps.switches.empty());
  EXPECT_EQ(steps.switches[0].step, 1);             // the first decision point already switches
  EXPECT_EQ(steps.switches[0].from, 0);
  EXPECT_EQ(steps.switches[0].to, 1);
  EXPECT_EQ(steps.switches[0].kind, "decision");
  ASSERT_GE(steps.starts.size(), 2u);
  EXPECT_EQ(steps.starts[1], 1);                    // the SQP restarts toward g* ...
  EXPECT_EQ(steps.start_x[1], ScriptedSteps::Rebuilt(1));  // ... at its rebuilt trajectory
  EXPECT_EQ(steps.steps, 200);                      // N_it steps, then one refinement
  ASSERT_EQ(steps.refines.size(), 1u);
}

TEST(SwitchOptLoop, NoSwitchInsideTheHysteresisBand) {
  for (bool honor_cutoff : {true, false}) {
    SCOPED_TRACE(honor_cutoff ? "evaluator honors the cutoff" : "evaluator returns g* regardless");
    for (double m : {1.0, 0.1}) {  // 1: M_thresh = tau_rel M_stay = 8e-3; 0.1: the floor tau_abs = 1e-3
      const double threshold = m == 1.0 ? 8e-3 : 1e-3;
      ScriptedSteps inside;
      inside.honor_cutoff = honor_cutoff;
      inside.merit = [m](int, int) { return m; };
      // Better than staying, but by less than the threshold: never a switch, and a decision point at every
      // one of the N_it iterations (no switch, so no cooldown).
      inside.m_hat = [&](int) { return m - threshold + 1e-6; };
      RunLoop(inside, Options());
      EXPECT_TRUE(inside.switches.empty()) << "m " << m << ": switched at " << inside.switches[0].step;
      EXPECT_EQ(inside.decisions.size(), 200u) << "m " << m;
      for (const auto& d : inside.decisions) EXPECT_NEAR(d.cutoff, m - threshold, 1e-12) << "step " << d.step;
      // Just beyond the threshold: a decision switch at the first decision point.
      ScriptedSteps beyond;
      beyond.honor_cutoff = honor_cutoff;
      beyond.merit = inside.merit;
      beyond.m_hat = [&](int) { return m - threshold - 1e-6; };
      RunLoop(beyond, Options());
      ASSERT_FALSE(beyond.switches.empty()) << "m " << m;
      EXPECT_EQ(beyond.switches[0].step, 1);
      EXPECT_EQ(beyond.switches[0].kind, "decision");
    }
  }
}

TEST(SwitchOptLoop, StayPredictionExtrapolatesTheMeritSlope) {
  // The merit falls as exp(-0.05 k): at step 1, M_stay = m_1 exp(-0.05 H) with H = 29 (eq. 8), far below
  // m_1. An alternative 10 % better than the current merit but worse than M_stay must not win.
  ScriptedSteps steps;
  steps.honor_cutoff = false;
  steps.merit = [](int c, int k) { return c == 0 ? std::exp(-0.05 * k) : 1.0; };
  steps.m_hat = [](int) { return 0.9 * std::exp(-0.05); };
  RunLoop(steps, Options());
  ASSERT_FALSE(steps.decisions.empty());
  const double m_stay = std::exp(-0.05) * std::exp(-0.05 * Horizon(1));
  EXPECT_NEAR(steps.decisions[0].cutoff, m_stay - 8e-3 * m_stay, 1e-12);
  EXPECT_TRUE(steps.switches.empty()) << "switched at step " << steps.switches[0].step
                                      << ": judged against the current merit, not M_stay";
}

TEST(SwitchOptLoop, CooldownSkipsMaxOfHorizonAndSlopeWindowIterations) {
  // An alternative always wins: switches at step 1, then at the first decision point after each cooldown
  // of max(H, w_slope) iterations, H taken at the switching iteration.
  ScriptedSteps early;
  early.m_hat = [](int) { return 0.5; };
  RunLoop(early, Options());
  std::vector<int> expected = {1};
  while (true) {
    const int next = expected.back() + std::max(Horizon(expected.back()), 12) + 1;
    if (next > 200) break;
    expected.push_back(next);
  }
  ASSERT_EQ(expected[1], 1 + 29 + 1);  // by hand: s_1 = 29 = H
  EXPECT_EQ(early.DecisionSteps(), expected);
  ASSERT_EQ(early.switches.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(early.switches[i].step, expected[i]);

  // Late in the budget H < w_slope = 12: the cooldown is w_slope. No alternative wins before step 151
  // (s_151 = floor(11.88) = 11), so every step until then is a decision point.
  ScriptedSteps late;
  late.m_hat = [](int t) { return t >= 151 ? 0.5 : 10.0; };
  RunLoop(late, Options());
  std::vector<int> late_expected;
  for (int t = 1; t <= 151; ++t) late_expected.push_back(t);
  for (int t : {164, 177, 190}) late_expected.push_back(t);  // 151 + 13, each H (10, 8, 7) < 12
  EXPECT_EQ(late.DecisionSteps(), late_expected);
  EXPECT_EQ(late.switches.size(), 4u);
  EXPECT_EQ(late.steps, 200);  // the cooldown skips decisions, never SQP steps
}

TEST(SwitchOptLoop, ColdSlopeIsLearnedFromTheFirstWSlopeStepsAfterEachStart) {
  // Candidate 0's merit falls as exp(-0.02 k), candidate 1's as 5 exp(-0.07 k), candidate 2's rises.
  // The alternative wins only at step 20 (to 1) and step 48, the first decision point after its cooldown (to 2).
  ScriptedSteps steps;
  steps.honor_cutoff = false;
  const double rate[3] = {-0.02, -0.07, 0.01};
  steps.merit = [&](int c, int k) { return (c == 1 ? 5.0 : 1.0) * std::exp(rate[c] * k); };
  steps.m_hat = [](int t) { return t == 20 || t == 48 ? 1e-4 : 10.0; };
  RunLoop(steps, Options());
  auto at = [&](int step) -> const ScriptedSteps::Decision& {
    for (const auto& d : steps.decisions)
      if (d.step == step) return d;
    ADD_FAILURE() << "no decision point at step " << step;
    return steps.decisions.front();
  };
  ASSERT_EQ(steps.switches.size(), 2u);
  EXPECT_EQ(steps.switches[0].step, 20);
  EXPECT_EQ(steps.switches[1].step, 20 + Horizon(20) + 1);
  ASSERT_EQ(steps.switches[1].step, 48);
  // Eq. 11's factor exp(b_cold H): b_cold_initial = -0.1 until w_slope = 12 steps have been measured ...
  EXPECT_NEAR(at(1).scoring.cold_factor, std::exp(-0.1 * Horizon(1)), 1e-12);
  EXPECT_NEAR(at(11).scoring.cold_factor, std::exp(-0.1 * Horizon(11)), 1e-12);
  // ... then the initial target's own slope ...
  EXPECT_NEAR(at(12).scoring.cold_factor, std::exp(-0.02 * Horizon(12)), 1e-12);
  EXPECT_NEAR(at(20).scoring.cold_factor, std::exp(-0.02 * Horizon(20)), 1e-12);
  // ... then the slope measured after the switch to candidate 1 ...
  EXPECT_NEAR(at(48).scoring.cold_factor, std::exp(-0.07 * Horizon(48)), 1e-12);
  // ... and a rising merit teaches b_cold = 0 (no predicted decrease), not a predicted rise.
  const int after_second = 48 + Horizon(48) + 1;
  EXPECT_NEAR(at(after_second).scoring.cold_factor, 1.0, 1e-15);
}

TEST(SwitchOptLoop, ScoringGetsTheShrinkingTailAndSwitchCost) {
  for (const char* method : {"switchopt", "switchopt-fullseed"}) {
    ScriptedSteps steps;
    TrialOptions o = Options();
    o.method = method;
    RunLoop(steps, o);
    ASSERT_EQ(steps.decisions.size(), 200u) << method;
    for (int t : {1, 100, 180}) {
      const ScriptedSteps::Decision& d = steps.decisions[t - 1];
      const int s_t = std::max(6, static_cast<int>(std::floor(30 - 0.12 * t)));  // eq. 9 by hand
      EXPECT_EQ(d.scoring.first_free, std::string(method) == "switchopt" ? 30 - s_t : 1) << method << " t " << t;
      EXPECT_NEAR(d.scoring.switch_cost, 0.05 * s_t / 30.0, 1e-15) << t;  // eq. 11's lambda_sw s_t / N
      EXPECT_EQ(d.scoring.rho_tail, 1e-3);
      EXPECT_EQ(d.scoring.rho_ik, 1e-2);
    }
  }
}

TEST(SwitchOptLoop, ExplorationAcceptsTheBestAlternativeAtRateEpsilon) {
  // No alternative ever wins a decision; an exploration draw (probability 0.1 per decision point) takes
  // the best alternative anyway, and asks the evaluator for the exact argmin (cutoff +inf).
  TrialOptions o = Options();
  o.switchopt.epsilon_explore = 0.1;
  int decisions = 0, explorations = 0;
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    ScriptedSteps steps;
    RunLoop(steps, o, seed);
    size_t next_switch = 0;
    for (const auto& d : steps.decisions) {
      ++decisions;
      if (d.cutoff != kInf) continue;
      ++explorations;
      ASSERT_LT(next_switch, steps.switches.size());
      EXPECT_EQ(steps.switches[next_switch].step, d.step);
      EXPECT_EQ(steps.switches[next_switch].to, d.current + 1);
      EXPECT_EQ(steps.switches[next_switch].kind, "exploration");
      ++next_switch;
    }
    EXPECT_EQ(next_switch, steps.switches.size()) << "a switch without an exploration draw";
  }
  ASSERT_GT(decisions, 2000);
  const double rate = static_cast<double>(explorations) / decisions;
  const double sigma = std::sqrt(0.1 * 0.9 / decisions);
  EXPECT_NEAR(rate, 0.1, 4 * sigma) << explorations << " of " << decisions;

  // The ablation never explores; epsilon = 1 explores at every decision point.
  o.method = "switchopt-noexplore";
  ScriptedSteps none;
  RunLoop(none, o);
  EXPECT_TRUE(none.switches.empty());
  o.method = "switchopt";
  o.switchopt.epsilon_explore = 1.0;
  ScriptedSteps always;
  RunLoop(always, o);
  ASSERT_FALSE(always.decisions.empty());
  for (const auto& d : always.decisions) EXPECT_EQ(d.cutoff, kInf);
  EXPECT_EQ(always.switches.size(), always.decisions.size());
}

TEST(SwitchOptLoop, SettlesOnlyWhenStagnantSuccessfulAndNoDecisionPossible) {
  // Merit 0.01 <= success_merit: M_stay - M_thresh = 0.009 is below every switch cost (>= 0.05 * 6 / 30),
  // so no decision switch is possible; the SQP reports convergence at its 5th step.
  TrialOptions o = Options();
  o.switchopt.stop_when_settled = true;
  o.switchopt.refine_max_steps = 7;
  auto make = [](double m) {
    ScriptedSteps s;
    s.merit = [m](int, int) { return m; };
    s.converged = [](int, int k) { return k >= 5; };
    return s;
  };
  ScriptedSteps settled = make(0.01);
  EXPECT_EQ(RunLoop(settled, o), "settled");
  EXPECT_EQ(settled.steps, 5);
  EXPECT_TRUE(settled.decisions.empty());  // no exploration: nothing could change the target
  ASSERT_EQ(settled.refines.size(), 1u);   // the final refinement still runs
  EXPECT_EQ(settled.refines[0], std::make_pair(5, 7));
  // Not a success: the run uses the whole budget.
  ScriptedSteps failing = make(0.05);
  o.success_merit = 0.03;
  EXPECT_EQ(RunLoop(failing, o), "budget");
  EXPECT_EQ(failing.steps, 200);
  // Without the rule: the paper's fixed budget.
  o.switchopt.stop_when_settled = false;
  ScriptedSteps budget = make(0.01);
  EXPECT_EQ(RunLoop(budget, o), "budget");
  EXPECT_EQ(budget.steps, 200);
}

TEST(SwitchOptLoop, RefinesTheBestOnceAfterTheBudget) {
  TrialOptions o = Options();
  o.switchopt.n_it = 37;
  o.switchopt.refine_max_steps = 11;
  ScriptedSteps steps;
  steps.m_hat = [](int) { return 0.5; };
  EXPECT_EQ(RunLoop(steps, o), "budget");
  EXPECT_EQ(steps.steps, 37);
  ASSERT_EQ(steps.refines.size(), 1u);
  EXPECT_EQ(steps.refines[0], std::make_pair(37, 11));  // after the last of the N_it steps
}

// Algorithm 1 line 21: the refinement restores the best snapshot of the whole run, whose target the loop
// may have left since. Candidate 0 (merit 1) is left at step 1 for candidate 1, whose merit falls to its
// lowest, 0.1, at its 10th step (global step 11) and then rises; at step 31 (the first decision point after
// the cooldown of H = 29) a wrong prediction (M_hat 0.05) moves the loop to candidate 2, which stays at 0.5
// to the end. The loop ends on candidate 2; the refinement must restore candidate 1.
TEST(SwitchOptLoop, RefinesTheBestTargetNotTheCurrentOne) {
  ScriptedSteps steps;
  steps.merit = [](int c, int k) {
    if (c == 1) return k == 0 ? 0.9 : 0.1 + 0.001 * std::abs(k - 10);
    return c == 0 ? 1.0 : 0.5;
  };
  steps.m_hat = [](int t) { return t == 1 ? 0.5 : t == 31 ? 0.05 : 10.0; };
  EXPECT_EQ(RunLoop(steps, Options()), "budget");
  ASSERT_EQ(steps.switches.size(), 2u);
  EXPECT_EQ(steps.switches[0].step, 1);
  EXPECT_EQ(steps.switches[1].step, 31);
  EXPECT_EQ(steps.current, 2);  // the loop ended away from its best target
  ASSERT_EQ(steps.refine_targets.size(), 1u);
  EXPECT_EQ(steps.refine_targets[0], 1) << "refined the loop's current target, not its best";

  // The best reached on the target the loop ends on: that one is refined. Candidate 2 now falls below 0.1.
  ScriptedSteps ends_best;
  ends_best.merit = [&](int c, int k) { return c == 2 ? std::max(0.05, 0.5 - 0.01 * k) : steps.merit(c, k); };
  ends_best.m_hat = steps.m_hat;
  RunLoop(ends_best, Options());
  ASSERT_EQ(ends_best.switches.size(), 2u);
  ASSERT_EQ(ends_best.refine_targets.size(), 1u);
  EXPECT_EQ(ends_best.refine_targets[0], 2);

  // A start's own merit counts (the recorder keeps the state right after each start): the initial target's
  // start at 0.01 is never beaten, so it is refined although its steps rise and the loop left it.
  ScriptedSteps start_best;
  start_best.merit = [&](int c, int k) { return c == 0 ? (k == 0 ? 0.01 : 1.0) : steps.merit(c, k); };
  start_best.m_hat = steps.m_hat;
  RunLoop(start_best, Options());
  ASSERT_FALSE(start_best.switches.empty());
  ASSERT_EQ(start_best.refine_targets.size(), 1u);
  EXPECT_EQ(start_best.refine_targets[0], 0);
}

}  // namespace
}  // namespace switchopt
