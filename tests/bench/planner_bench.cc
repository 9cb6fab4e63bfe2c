// One SQP step (N = 30, 10 DOF, scene 10) and whole trials per method on scene 10's drill. Reports the
// medians Google Benchmark measures (--benchmark_repetitions=N --benchmark_report_aggregates_only=true).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "planner/strategy/candidate_evaluator.h"
#include "planner/grasp/grasp_generator.h"
#include "planner/grasp/ik_cache.h"
#include "planner/trajopt/sqp_solver.h"
#include "planner/strategy/switchopt_rules.h"
#include "planner/trial/trial.h"
#include "tests/sqp_presets.h"
#include "sim/collision_query.h"
#include "sim/kinematics.h"

namespace switchopt {
namespace {

World& Scene10() {
  static std::unique_ptr<World> world = [] {
    auto w = World::Load(10);
    w->SetQueryDistance(ProblemOptions{}.query_distance_m);
    return w;
  }();
  return *world;
}

World& Scene25() {
  static std::unique_ptr<World> world = [] {
    auto w = World::Load(25);
    w->SetQueryDistance(ProblemOptions{}.query_distance_m);
    return w;
  }();
  return *world;
}

// SwitchOpt's defaults at a decision point with b_cold before it is measured and a fixed editable tail of
// s_t = 29 (every waypoint but q_0; ShrinkingTail would give 28 at t = 12), so H = 29.
CandidateScoring EarlyDecisionScoring(const ProblemOptions& problem, const JointVector& q_ik_current) {
  const SwitchOptOptions o;
  const int s_t = problem.num_waypoints - 1;
  CandidateScoring scoring;
  scoring.first_free = problem.num_waypoints - s_t;
  scoring.cold_factor = std::exp(o.b_cold_initial * HorizonFromTail(s_t, o));
  scoring.switch_cost = o.lambda_sw * s_t / problem.num_waypoints;
  scoring.rho_tail = o.rho_tail;
  scoring.rho_ik = o.rho_ik;
  scoring.q_ik_current = q_ik_current;
  return scoring;
}

// How SwitchOpt's candidate scoring grows with K (issue: "measure how time per evaluation grows with K").
// Scene 25's sugar box (about 44 % of its candidates reachable), a decision point 12 steps into a solve
// toward the first reachable candidate (tail s_t = 29 of 30). IK is computed beforehand (its cost is
// grasp_bench's). Two regimes: the exact argmin over every candidate (cutoff +inf: what an exploration
// draw needs) and the branch and bound against the decision threshold of that moment. Counters: K, reachable
// candidates, exact evaluations per decision, seconds per exact evaluation (time_per_eval).
void BM_CandidateScoring(benchmark::State& state) {
  World* world = &Scene25();
  const bool exact_argmin = state.range(1) == 1;
  GraspGeneratorOptions gen;
  gen.count = static_cast<int>(state.range(0));
  const GraspSet grasps = GenerateGrasps(*world, "004_sugar_box", gen);
  const ProblemOptions problem;
  IkCache ik(*world, grasps, problem.margins.FinalApproach(), IkOptions{}, 0);
  std::vector<CandidateInput> inputs;
  for (size_t c = 0; c < grasps.grasps.size(); ++c) {
    const IkSolution& s = ik.Get(static_cast<int>(c));
    if (!s.reachable) continue;
    const GraspTarget t{grasps.grasps[c].index, grasps.WorldGrasp(c), grasps.WorldStandoff(c), grasps.grasps[c].opening_m};
    inputs.push_back({static_cast<int>(c), t, s.q_standoff, s.q_grasp});
  }
  if (inputs.size() < 2) {
    state.SkipWithError("fewer than two reachable sugar-box grasps");
    return;
  }
  const CandidateInput current = inputs.front();
  inputs.erase(inputs.begin());
  SqpSolver solver(*world, problem, SqpOptions{}, "004_sugar_box");
  solver.Init(current.target, InterpolateSeed(problem, StartConfiguration(RightArm()), current.q_standoff, current.q_grasp,
                                              current.target.opening_m));
  for (int i = 0; i < 12; ++i) solver.Step();
  const SwitchOptOptions o;
  const CandidateScoring scoring = EarlyDecisionScoring(problem, current.q_grasp);
  const double m = solver.merit();
  const double cutoff = exact_argmin ? INFINITY : m - SwitchThreshold(m, o);
  WorkerPool pool(1);
  CandidateEvaluator evaluator(*world, problem, "004_sugar_box", pool, 1);
  int evaluations = 0, decisions = 0;
  for (auto _ : state) {
    const int before = evaluator.exact_evaluations();
    benchmark::DoNotOptimize(evaluator.Best(solver.trajectory(), inputs, scoring, cutoff));
    evaluations += evaluator.exact_evaluations() - before;
    ++decisions;
  }
  state.counters["K"] = static_cast<double>(grasps.grasps.size());
  state.counters["reachable"] = static_cast<double>(inputs.size() + 1);
  state.counters["evals_per_decision"] = static_cast<double>(evaluations) / decisions;
  if (evaluations > 0)  // the bound may prune every candidate: then there is no evaluation to time
    state.counters["time_per_eval"] = benchmark::Counter(static_cast<double>(evaluations),
                                                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CandidateScoring)
    ->ArgsProduct({{25, 50, 100, 200, 300}, {0, 1}})
    ->ArgNames({"K", "exact_argmin"})
    ->Unit(benchmark::kMillisecond);

// SwitchOpt's first decision point with its IK (issue 23, "IK on demand"): scene 25's sugar box, the solver
// 12 steps toward the first reachable candidate of the set (tail 29 of 30, b_cold before it is measured),
// the exact argmin over all candidates (cutoff +inf, an exploration draw: the most an evaluation needs).
// Each iteration starts from an empty IkCache, one thread. prefetch 1: the IK of every candidate first,
// then the evaluator over the reachable ones (what SwitchOpt did before IK on demand); prefetch 0: the
// evaluator asks for IK only where a candidate may still win. Counters: K, IK solved, exact merits.
class BenchIk : public CandidateIkSource {
 public:
  BenchIk(IkCache& ik, WorkerPool& pool) : ik_(ik), pool_(pool) {}
  void Solve(const std::vector<int>& candidates) override { ik_.Prefetch(candidates, pool_, 1); }
  const IkSolution& Get(int candidate) override { return ik_.Get(candidate); }

 private:
  IkCache& ik_;
  WorkerPool& pool_;
};

void BM_FirstDecision(benchmark::State& state) {
  World* world = &Scene25();
  const bool prefetch = state.range(1) == 1;
  GraspGeneratorOptions gen;
  gen.count = static_cast<int>(state.range(0));
  const GraspSet grasps = GenerateGrasps(*world, "004_sugar_box", gen);
  const ProblemOptions problem;
  const IkOptions ik_options;
  IkCache setup(*world, grasps, problem.margins.FinalApproach(), ik_options, 0);
  int current = 0;
  while (current < static_cast<int>(grasps.grasps.size()) && !setup.Get(current).reachable) ++current;
  if (current == static_cast<int>(grasps.grasps.size())) {
    state.SkipWithError("no reachable sugar-box grasp");
    return;
  }
  auto target = [&](int c) {
    return GraspTarget{grasps.grasps[c].index, grasps.WorldGrasp(c), grasps.WorldStandoff(c), grasps.grasps[c].opening_m};
  };
  SqpSolver solver(*world, problem, SqpOptions{}, "004_sugar_box");
  solver.Init(target(current), InterpolateSeed(problem, StartConfiguration(RightArm()), setup.Get(current).q_standoff,
                                               setup.Get(current).q_grasp, grasps.grasps[current].opening_m));
  for (int i = 0; i < 12; ++i) solver.Step();
  const CandidateScoring scoring = EarlyDecisionScoring(problem, setup.Get(current).q_grasp);
  std::vector<CandidatePose> poses;
  for (int c = 0; c < static_cast<int>(grasps.grasps.size()); ++c)
    if (c != current) poses.push_back({c, target(c)});
  WorkerPool pool(1);
  int solved = 0, evaluations = 0, decisions = 0;
  for (auto _ : state) {
    IkCache ik(*world, grasps, problem.margins.FinalApproach(), ik_options, 0);
    ik.Get(current);
    CandidateEvaluator evaluator(*world, problem, "004_sugar_box", pool, 1, ik_options);
    if (prefetch) {
      std::vector<int> all(grasps.grasps.size());
      for (size_t c = 0; c < all.size(); ++c) all[c] = static_cast<int>(c);
      ik.Prefetch(all, pool, 1);
      std::vector<CandidateInput> inputs;
      for (const CandidatePose& p : poses)
        if (ik.Get(p.candidate).reachable)
          inputs.push_back({p.candidate, p.target, ik.Get(p.candidate).q_standoff, ik.Get(p.candidate).q_grasp});
      benchmark::DoNotOptimize(evaluator.Best(solver.trajectory(), inputs, scoring, INFINITY));
    } else {
      BenchIk source(ik, pool);
      benchmark::DoNotOptimize(evaluator.Best(solver.trajectory(), poses, scoring, INFINITY, source));
    }
    solved += ik.computed();
    evaluations += evaluator.exact_evaluations();
    ++decisions;
  }
  state.counters["K"] = static_cast<double>(grasps.grasps.size());
  state.counters["ik_solved"] = static_cast<double>(solved) / decisions;
  state.counters["exact_merits"] = static_cast<double>(evaluations) / decisions;
}
BENCHMARK(BM_FirstDecision)
    ->ArgsProduct({{50, 300, 600}, {0, 1}})
    ->ArgNames({"K", "prefetch"})
    ->Unit(benchmark::kMillisecond);

// The paper's seed toward the drill's first reachable grasp on scene 10 (default options, IK seed 0).
struct DrillSeed {
  GraspTarget target;
  Trajectory seed;
};
std::optional<DrillSeed> FirstReachableDrillSeed(const World& world) {
  const GraspSet grasps = GenerateGrasps(world, "035_power_drill", GraspGeneratorOptions{});
  IkCache ik(world, grasps, ProblemOptions{}.margins.FinalApproach(), IkOptions{}, 0);
  for (int c = 0; c < static_cast<int>(grasps.grasps.size()); ++c) {
    if (!ik.Get(c).reachable) continue;
    DrillSeed d{{grasps.grasps[c].index, grasps.WorldGrasp(c), grasps.WorldStandoff(c), grasps.grasps[c].opening_m}, {}};
    d.seed = InterpolateSeed(ProblemOptions{}, StartConfiguration(RightArm()), ik.Get(c).q_standoff,
                             ik.Get(c).q_grasp, d.target.opening_m);
    return d;
  }
  return std::nullopt;
}

// Steps from the paper's seed toward the drill's first reachable grasp; the solver is re-initialized
// whenever it converges so that every timed call is a real step.
void SqpSteps(benchmark::State& state, const SqpOptions& options) {
  World& world = Scene10();
  const std::optional<DrillSeed> drill = FirstReachableDrillSeed(world);
  if (!drill) {
    state.SkipWithError("no reachable drill grasp");
    return;
  }
  SqpSolver solver(world, ProblemOptions{}, options, "035_power_drill");
  solver.Init(drill->target, drill->seed);
  const SqpStatistics before = solver.statistics();
  for (auto _ : state) {
    if (solver.Step().converged) {
      state.PauseTiming();
      solver.Init(drill->target, drill->seed);
      state.ResumeTiming();
    }
  }
  // Where a step's time goes (wall clock per step, ms; the re-initializations' exact merits included).
  const SqpStatistics d = solver.statistics().Since(before);
  const double steps = std::max(1, d.steps);
  state.counters["linearize_ms"] = d.linearize_ms / steps;
  state.counters["subproblem_ms"] = d.subproblem_ms / steps;
  state.counters["evaluate_ms"] = d.evaluate_ms / steps;
  state.counters["solves_per_step"] = d.subproblem_solves / steps;
  // Inside Ceres, per solve: LM iterations, rejected ones, evaluations, line-search contractions, time splits.
  const double solves = std::max(1, d.subproblem_solves);
  state.counters["lm_its"] = d.lm_iterations / solves;
  state.counters["lm_rejected"] = d.lm_rejected / solves;
  state.counters["res_evals"] = d.residual_evaluations / solves;
  state.counters["jac_evals"] = d.jacobian_evaluations / solves;
  state.counters["ls_steps"] = d.line_search_steps / solves;
  state.counters["linsolve_ms"] = d.linear_solver_ms / solves;
  state.counters["res_eval_ms"] = d.residual_eval_ms / solves;
  state.counters["jac_eval_ms"] = d.jacobian_eval_ms / solves;
}
void BM_SqpStep(benchmark::State& state) { SqpSteps(state, SqpOptions{}); }
BENCHMARK(BM_SqpStep)->Unit(benchmark::kMillisecond);
// The same with the old default: Ceres' own LM start (radius 1e4) afresh every solve, 5 LM iterations.
void BM_SqpStepCeresLmStart(benchmark::State& state) { SqpSteps(state, CeresOwnLmStart(SqpOptions{})); }
BENCHMARK(BM_SqpStepCeresLmStart)->Unit(benchmark::kMillisecond);
// The same with Ceres' projected line search capped at 10 trial points instead of 20 (not the default:
// README, "The SQP step").
void BM_SqpStepLineSearch10(benchmark::State& state) {
  SqpOptions o;
  o.subproblem_line_search_iterations = 10;
  SqpSteps(state, o);
}
BENCHMARK(BM_SqpStepLineSearch10)->Unit(benchmark::kMillisecond);

// One collision query with gradients (what a linearization does per waypoint) along the seed toward the
// drill's first reachable grasp on scene 10, waypoint after waypoint of its 30 (sim_bench's BM_CollisionQuery
// is one fixed pose); the kinematics are set inside the timed loop. Counters: listed pairs, pairs found per
// query.
void BM_CollisionQueriesAlongSeed(benchmark::State& state) {
  World& world = Scene10();
  const std::optional<DrillSeed> drill = FirstReachableDrillSeed(world);
  if (!drill) {
    state.SkipWithError("no reachable drill grasp");
    return;
  }
  const ProblemOptions problem;
  const Trajectory& seed = drill->seed;
  const CollisionQuery query(world, problem.margins.Transit(), "035_power_drill");
  Kinematics kin(world);
  std::vector<ContactPair> pairs;
  size_t i = 0, found = 0, queries = 0;
  for (auto _ : state) {
    kin.SetConfiguration(seed[i++ % seed.size()]);
    query.Query(kin, true, &pairs);
    found += pairs.size();
    ++queries;
  }
  state.counters["listed_pairs"] = static_cast<double>(QueryPairs(world).size());
  state.counters["found_per_query"] = static_cast<double>(found) / queries;
}
BENCHMARK(BM_CollisionQueriesAlongSeed)->Unit(benchmark::kMicrosecond);

// Time to finish of one trial (the result's own clock, IK included), seeds 0..19 in turn.
void BM_Trial(benchmark::State& state, const std::string& method) {
  World& world = Scene10();
  uint64_t seed = 0;
  double finish_ms = 0;
  int successes = 0, trials = 0;
  for (auto _ : state) {
    TrialOptions o;
    o.method = method;
    o.seed = seed++ % 20;
    const TrialResult r = RunTrial(world, o);
    finish_ms += r.time_to_finish_ms;
    successes += r.success;
    ++trials;
  }
  state.counters["finish_ms"] = finish_ms / trials;
  state.counters["success"] = static_cast<double>(successes) / trials;
}
BENCHMARK_CAPTURE(BM_Trial, single, std::string("single"))->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK_CAPTURE(BM_Trial, switchopt, std::string("switchopt"))->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace
}  // namespace switchopt
