// Grasp generation and grasp IK on scene 10 (issue 3): generation time for 300 grasps per object, the
// full 300-candidate IK pass (target <= 1 s), the median IK time per candidate and the share of reachable
// candidates (reported as counters).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>

#include "planner/grasp/grasp_generator.h"
#include "planner/grasp/ik_cache.h"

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

BENCHMARK(BM_GenerateGrasps)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IkPass)->ArgsProduct({{0, 1, 2, 3, 4}, {1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IkPerCandidate)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace switchopt
