// Timings of one trial's execution and figures on scene 10 (reports only, never asserts):
//  - BM_ExecuteGrasp: a full grasp of the tomato soup can in physics (approach, close, lift, hold);
//    counters: simulated seconds and the real-time factor.
//  - BM_WriteFilmstrip/N: WriteFilmstrip with N snapshots of 640x480 (context setup + N frames + PNG);
//    the per-frame cost is the difference between N = 6 and N = 1, divided by 5.
// Run e.g. `trial_bench --benchmark_repetitions=3`.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <unistd.h>

#include "render/trial_figures.h"
#include "sim/executor.h"

namespace switchopt {
namespace {

JointVector Config(std::initializer_list<double> arm, double finger) {
  JointVector q;
  int i = 0;
  for (double a : arm) q[i++] = a;
  q[8] = q[9] = finger;
  return q;
}

// The hand-made can grasp of tests/grasp_fixture.h, as joint values (IK solved once, offline):
// via pose above the table edge, standoff, grasp.
std::vector<JointVector> CanPlan() {
  return {Config({0.28, -0.616, -0.708, 0.945, 2.356, -1.832, 0.416, -0.474}, 0.0),
          Config({0.35, 1.332, 0.174, 1.558, 1.730, -1.110, -1.076, -1.942}, 0.04),
          Config({0.35, 1.478, 0.221, 1.594, 1.344, -1.120, -0.830, -2.001}, 0.04)};
}

const World& Scene10() {
  static const std::unique_ptr<World> world = World::Load(10);
  return *world;
}

void BM_ExecuteGrasp(benchmark::State& state) {
  const World& world = Scene10();
  ExecutionResult r;
  for (auto _ : state) r = ExecuteGrasp(world, CanPlan(), "005_tomato_soup_can", 0.08);
  state.counters["sim_s"] = r.sim_time_s;
  state.counters["rtf"] = r.real_time_factor;
  state.counters["success"] = r.success;
}
BENCHMARK(BM_ExecuteGrasp)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_WriteFilmstrip(benchmark::State& state) {
  const World& world = Scene10();
  static const ExecutionResult result = ExecuteGrasp(world, CanPlan(), "005_tomato_soup_can", 0.08);
  render::FilmstripOptions options;
  options.width = 640;
  options.height = 480;
  options.frames = static_cast<int>(state.range(0));
  const std::string path = "/tmp/switchopt_trial_bench_" + std::to_string(getpid()) + ".png";
  for (auto _ : state) render::WriteFilmstrip(world, result, path, options);
  std::remove(path.c_str());
}
BENCHMARK(BM_WriteFilmstrip)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace switchopt
