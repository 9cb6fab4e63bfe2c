#include "planner/strategy/switchopt_strategy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/seeded_stream.h"
#include "planner/strategy/switchopt_rules.h"

namespace switchopt {
namespace {

// The state of one run of Algorithm 1; one method per part of it.
class SwitchOptRun {
 public:
  SwitchOptRun(SwitchOptSteps& steps, const TrialOptions& options, std::mt19937_64& rng)
      : steps_(steps), options_(options), rng_(rng), o_(EffectiveOptions(options)),
        n_(options.problem.num_waypoints), b_cold_(o_.b_cold_initial) {}

  std::string Run(int initial, const Trajectory& x0) {
    current_ = initial;
    StartOn(current_, x0);                   // lines 1-3
    std::string termination = "budget";
    for (int t = 1; t <= o_.n_it; ++t) {
      Step();                                // lines 5-6
      if (cooldown_ > 0) {                   // lines 7-9
        --cooldown_;
        continue;
      }
      if (!ConsiderSwitch(t)) {              // lines 10-20
        termination = "settled";
        break;
      }
    }
    steps_.RefineBest(best_target_, o_.refine_max_steps);  // line 21: the best target, not current_
    return termination;
  }

 private:
  static SwitchOptOptions EffectiveOptions(const TrialOptions& options) {
    SwitchOptOptions o = options.switchopt;
    if (options.method == "switchopt-noexplore") o.epsilon_explore = 0.0;
    if (options.method == "switchopt-fullseed") o.full_seed = true;
    return o;
  }

  void StartOn(int candidate, const Trajectory& x) {
    merits_ = {steps_.StartOn(candidate, x)};
    ConsiderBest(merits_.back());
    converged_ = false;
    learn_cold_slope_ = true;
  }

  void Step() {
    const StepResult r = steps_.Step();
    merits_.push_back(r.merit);
    ConsiderBest(r.merit);
    converged_ = r.converged;
    // b_cold: the log-slope of the first w_slope steps after a (re)start, i.e. how a fresh target's merit
    // actually falls. Before the first such measurement it is b_cold_initial.
    if (learn_cold_slope_ && static_cast<int>(merits_.size()) > o_.w_slope) {
      b_cold_ = std::min(0.0, LogMeritSlope(merits_, o_.w_slope + 1));
      learn_cold_slope_ = false;
    }
  }

  // The lowest merit of the whole run and the target it was reached on (strictly lower replaces, as the
  // trial's recorder keeps its best snapshot).
  void ConsiderBest(double merit) {
    if (best_target_ < 0 || merit < best_merit_) {
      best_merit_ = merit;
      best_target_ = current_;
    }
  }

  // SwitchOptOptions::stop_when_settled: the current target stopped improving with a successful merit.
  bool CurrentTargetStagnated() const {
    return converged_ || MeritStagnated(merits_, options_.sqp.stagnation_window, options_.sqp.stagnation_rel);
  }

  // Returns false when the run has settled (see SwitchOptOptions::stop_when_settled).
  bool ConsiderSwitch(int t) {
    const int s_t = ShrinkingTail(t, n_, o_.n_it, options_.problem.standoff_from_end);
    const int h = HorizonFromTail(s_t, o_);
    const double m_stay = PredictMerit(merits_.back(), LogMeritSlope(merits_, o_.w_slope), h);
    const double switch_cost = o_.lambda_sw * static_cast<double>(s_t) / n_;
    // A decision switch needs M_hat < M_stay - M_thresh, and no candidate's M_hat is below the switch cost.
    const double decision_limit = m_stay - SwitchThreshold(m_stay, o_);
    const bool no_decision_possible = decision_limit <= switch_cost;
    if (o_.stop_when_settled && no_decision_possible && merits_.back() <= options_.success_merit &&
        CurrentTargetStagnated())
      return false;
    // Drawn at every decision point, so the exploration stream does not depend on the candidates' scores.
    const bool explore = UniformDraw(rng_, 0.0, 1.0) < o_.epsilon_explore;
    // Without exploration only a candidate below the decision limit matters: skip the evaluation when
    // none can be.
    if (!explore && no_decision_possible) return true;
    CandidateScoring scoring;
    scoring.first_free = o_.full_seed ? 1 : std::max(1, n_ - s_t);
    scoring.cold_factor = std::exp(b_cold_ * h);
    scoring.switch_cost = switch_cost;
    scoring.rho_tail = o_.rho_tail;
    scoring.rho_ik = o_.rho_ik;
    const double cutoff = explore ? std::numeric_limits<double>::infinity() : decision_limit;
    const CandidateScore best = steps_.BestAlternative(current_, scoring, cutoff);
    if (!best.valid) return true;
    const bool decision = DecisionSwitch(best.m_hat, m_stay, o_);
    if (!decision && !explore) return true;
    steps_.OnSwitch(current_, best.candidate, decision ? "decision" : "exploration");
    current_ = best.candidate;
    StartOn(current_, best.x);  // new goal and standoff; the SQP re-initialized at the rebuilt trajectory
    cooldown_ = std::max(h, o_.w_slope);
    return true;
  }

  SwitchOptSteps& steps_;
  const TrialOptions& options_;
  std::mt19937_64& rng_;
  SwitchOptOptions o_;
  int n_;
  double b_cold_;
  int current_ = -1;
  int cooldown_ = 0;
  int best_target_ = -1;        // see ConsiderBest
  double best_merit_ = 0;
  std::vector<double> merits_;  // since the last (re)start
  bool converged_ = false;      // the last step's SQP convergence
  bool learn_cold_slope_ = true;
};

// The trial's IkCache as the evaluator's IK source: each batch on the trial's pool.
class TrialIk : public CandidateIkSource {
 public:
  explicit TrialIk(TrialContext& ctx) : ctx_(ctx) {}
  void Solve(const std::vector<int>& candidates) override { ctx_.ik.Prefetch(candidates, ctx_.pool, ctx_.threads()); }
  const IkSolution& Get(int candidate) override { return ctx_.ik.Get(candidate); }

 private:
  TrialContext& ctx_;
};

// SwitchOptSteps on a trial: the SQP solver, the recorder, the per-trial IK cache and the candidates.
class TrialSteps : public SwitchOptSteps {
 public:
  explicit TrialSteps(TrialContext& ctx)
      : ctx_(ctx), ik_(ctx),
        candidates_(ctx.world, ctx.options.problem, ctx.options.object, ctx.pool, ctx.threads(), ctx.options.ik) {
    for (int c = 0; c < static_cast<int>(ctx.grasps.grasps.size()); ++c) poses_.push_back({c, ctx.Target(c)});
  }

  double StartOn(int candidate, const Trajectory& x) override {
    ctx_.solver.Init(ctx_.Target(candidate), x);
    ctx_.recorder.ConsiderCurrent(ctx_.solver);
    return ctx_.solver.merit();
  }

  StepResult Step() override {
    const StepResult r = ctx_.solver.Step();
    ctx_.recorder.OnStep(r, ctx_.solver);
    return r;
  }

  CandidateScore BestAlternative(int current, CandidateScoring s, double cutoff) override {
    s.q_ik_current = ctx_.ik.Get(current).q_grasp;
    const double t0 = ctx_.recorder.ElapsedMs();
    const int before = candidates_.exact_evaluations();
    CandidateScore best = candidates_.Best(ctx_.solver.trajectory(), Alternatives(current), s, cutoff, ik_);
    ctx_.candidate_eval_ms += ctx_.recorder.ElapsedMs() - t0;
    ctx_.candidate_evaluations += candidates_.exact_evaluations() - before;
    ++ctx_.decision_points;
    return best;
  }

  void OnSwitch(int from, int to, const std::string& kind) override {
    ctx_.recorder.OnSwitch(Index(from), Index(to), kind);
  }

  void RefineBest(int best_target, int max_steps) override {
    const Snapshot best = ctx_.recorder.best();
    // The recorder saw the same merits as the loop (StartOn's and every Step's), so both name one target.
    if (best.target.index != Index(best_target))
      throw std::logic_error("SwitchOpt: the recorder's best snapshot is on grasp " + std::to_string(best.target.index) +
                             ", the loop's best target is grasp " + std::to_string(Index(best_target)));
    ctx_.solver.Init(best.target, best.x);
    ctx_.solver.SolveUntilStagnation([&](const StepResult& r) { ctx_.recorder.OnStep(r, ctx_.solver); }, max_steps);
  }

 private:
  // Every candidate but the current one and those whose IK is known to fail (the evaluator asks for the
  // IK of the others only when they may win: IK on demand).
  std::vector<CandidatePose> Alternatives(int current) {
    std::vector<CandidatePose> out;
    for (const CandidatePose& p : poses_)
      if (p.candidate != current && !ctx_.ik.KnownUnreachable(p.candidate)) out.push_back(p);
    return out;
  }

  int Index(int candidate) const { return ctx_.grasps.grasps[candidate].index; }

  TrialContext& ctx_;
  TrialIk ik_;
  CandidateEvaluator candidates_;
  std::vector<CandidatePose> poses_;  // every candidate's targets
};

}  // namespace

std::string RunSwitchOpt(SwitchOptSteps& steps, const TrialOptions& options, int initial, const Trajectory& x0,
                         std::mt19937_64& rng) {
  return SwitchOptRun(steps, options, rng).Run(initial, x0);
}

std::string SwitchOptStrategy::Run(TrialContext& ctx) {
  TrialSteps steps(ctx);
  const int initial = ctx.candidate_order.front();
  return RunSwitchOpt(steps, ctx.options, initial, ctx.Seed(initial), ctx.rng);
}

}  // namespace switchopt
