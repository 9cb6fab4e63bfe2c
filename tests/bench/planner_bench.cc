// One SQP step (N = 30, 10 DOF, scene 10) and whole trials per method on scene 10's drill. Reports the
// medians Google Benchmark measures (--benchmark_repetitions=N --benchmark_report_aggregates_only=true).
#include <benchmark/benchmark.h>

#include "planner/grasp_generator.h"
#include "planner/ik_cache.h"
#include "planner/sqp_solver.h"
#include "planner/trial.h"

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

// Steps from the paper's seed toward the drill's first reachable grasp; the solver is re-initialized
// whenever it converges so that every timed call is a real step.
void BM_SqpStep(benchmark::State& state) {
  World& world = Scene10();
  const GraspSet grasps = GenerateGrasps(world, "035_power_drill", GraspGeneratorOptions{});
  IkCache ik(world, grasps, ProblemOptions{}.margins, IkOptions{}, 0);
  int c = 0;
  while (c < static_cast<int>(grasps.grasps.size()) && !ik.Get(c).reachable) ++c;
  if (c == static_cast<int>(grasps.grasps.size())) {
    state.SkipWithError("no reachable drill grasp");
    return;
  }
  GraspTarget target{grasps.grasps[c].index, grasps.WorldGrasp(c), grasps.WorldStandoff(c), grasps.grasps[c].opening_m};
  const ProblemOptions problem;
  const Trajectory seed =
      InterpolateSeed(problem, StartConfiguration(), ik.Get(c).q_standoff, ik.Get(c).q_grasp, target.opening_m);
  SqpSolver solver(world, problem, SqpOptions{}, "035_power_drill");
  solver.Init(target, seed);
  for (auto _ : state) {
    if (solver.Step().converged) {
      state.PauseTiming();
      solver.Init(target, seed);
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_SqpStep)->Unit(benchmark::kMillisecond);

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
