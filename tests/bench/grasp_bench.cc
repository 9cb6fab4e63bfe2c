// Grasp generation and grasp IK on scene 10 (issue 3): generation time for 300 grasps per object, the
// full 300-candidate IK pass (target <= 1 s), the median IK time per candidate and the share of reachable
// candidates (reported as counters), and the pose IK's time per solve and per iteration.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <random>

#include "planner/grasp/grasp_generator.h"
#include "planner/grasp/ik_cache.h"
#include "sim/pose_ik.h"

namespace switchopt {
namespace {

constexpr int kScene = 10;

const World& SceneWorld() {
  static const std::unique_ptr<World> world = World::Load(kScene);
  return *world;
}

const GraspSet& Grasps(int object) {
  static std::map<int, GraspSet> sets;
  auto it = sets.find(object);
  if (it == sets.end()) it = sets.emplace(object, GenerateGrasps(SceneWorld(), SceneWorld().object_names().at(object))).first;
  return it->second;
}

void BM_GenerateGrasps(benchmark::State& state) {
  const std::string& object = SceneWorld().object_names().at(state.range(0));
  size_t n = 0;
  for (auto _ : state) n = GenerateGrasps(SceneWorld(), object).grasps.size();
  state.SetLabel(object);
  state.counters["grasps"] = static_cast<double>(n);
}

// One trial's full IK pass over all candidates (a fresh cache each time), on state.range(1) threads.
void BM_IkPass(benchmark::State& state) {
  const GraspSet& set = Grasps(state.range(0));
  std::vector<int> all(set.grasps.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  int reachable = 0;
  for (auto _ : state) {
    IkCache cache(SceneWorld(), set, CollisionMargins{}, IkOptions{}, 1);
    WorkerPool pool(static_cast<int>(state.range(1)));
    cache.Prefetch(all, pool, pool.size());
    reachable = 0;
    for (int i : all) reachable += cache.Get(i).reachable;
  }
  state.SetLabel(set.object);
  state.counters["candidates"] = static_cast<double>(all.size());
  state.counters["reachable"] = reachable;
  state.counters["reachable_share"] = all.empty() ? 0.0 : static_cast<double>(reachable) / all.size();
}

// Median and maximum single-thread IK time per candidate.
void BM_IkPerCandidate(benchmark::State& state) {
  const GraspSet& set = Grasps(state.range(0));
  std::vector<double> ms;
  for (auto _ : state) {
    GraspIk solver(SceneWorld(), CollisionMargins{}, set.object, IkOptions{});
    ms.clear();
    for (int i = 0; i < static_cast<int>(set.grasps.size()); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(solver.SolveGrasp(set.WorldGrasp(i), set.WorldStandoff(i), set.grasps[i].opening_m, i));
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  state.SetLabel(set.object);
  if (ms.empty()) return;
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["max_ms"] = ms.back();
}

// The pose IK alone (what a grasp IK repeats per seed): each candidate's grasp pose from the start
// configuration and 7 random in-limit seeds, a fixed stream; time per solve and per LM iteration.
void BM_PoseIkSolve(benchmark::State& state) {
  const GraspSet& set = Grasps(state.range(0));
  const World& world = SceneWorld();
  PoseIk ik(world);
  std::vector<JointVector> seeds(8, world.start_configuration());
  std::mt19937_64 rng(7);
  for (size_t s = 1; s < seeds.size(); ++s)
    for (int j = 0; j < kArmDof; ++j)
      seeds[s][j] = std::uniform_real_distribution<double>(world.lower_limits()[j], world.upper_limits()[j])(rng);
  long solves = 0, iterations = 0, converged = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state)
    for (int i = 0; i < static_cast<int>(set.grasps.size()); ++i)
      for (const JointVector& seed : seeds) {
        const PoseIk::Result r = ik.Solve(set.WorldGrasp(i), seed);
        ++solves;
        iterations += r.iterations;
        converged += r.converged;
      }
  state.SetLabel(set.object);
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  state.counters["us_per_solve"] = us / std::max(1L, solves);
  state.counters["us_per_iteration"] = us / std::max(1L, iterations);
  state.counters["iterations_per_solve"] = static_cast<double>(iterations) / std::max(1L, solves);
  state.counters["converged_share"] = static_cast<double>(converged) / std::max(1L, solves);
}

BENCHMARK(BM_GenerateGrasps)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IkPass)->ArgsProduct({{0, 1, 2, 3, 4}, {1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IkPerCandidate)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_PoseIkSolve)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace switchopt
