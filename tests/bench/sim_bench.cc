// FK + Jacobian and the full collision query on scene 10 (issue: foundation benchmarks). Reports; never asserts.
#include <benchmark/benchmark.h>

#include "sim/collision_query.h"

namespace switchopt {
namespace {

World& Scene10(double query_distance_m) {
  static std::unique_ptr<World> world = World::Load(10);
  world->SetQueryDistance(query_distance_m);
  return *world;
}

void BM_FkAndJacobian(benchmark::State& state) {
  World& world = Scene10(0.05);
  Kinematics kin(world);
  const int site = world.FrameSite(RightArm().grasp_frame);
  JointVector q = OfferConfiguration(RightArm());
  for (auto _ : state) {
    q[1] += 1e-9;  // a new configuration every time: no caching anywhere
    kin.SetConfiguration(q);
    benchmark::DoNotOptimize(kin.FramePose(site));
    benchmark::DoNotOptimize(kin.Jacobian(site));
  }
}
BENCHMARK(BM_FkAndJacobian);

// The collision query alone (kinematics already set), at the 5 cm margin and at the planner's 2.5 cm.
void BM_CollisionQuery(benchmark::State& state) {
  World& world = Scene10(state.range(0) / 1000.0);
  Kinematics kin(world);
  CollisionQuery query(world, CollisionMargins{}, "035_power_drill");
  kin.SetConfiguration(state.range(1) ? OfferConfiguration(RightArm()) : StartConfiguration(RightArm()));
  std::vector<ContactPair> pairs;
  for (auto _ : state) {
    query.Query(kin, /*with_gradients=*/true, &pairs);
    benchmark::DoNotOptimize(pairs.data());
  }
  state.counters["pairs"] = static_cast<double>(pairs.size());
}
BENCHMARK(BM_CollisionQuery)->ArgNames({"margin_mm", "offer_pose"})->Args({50, 0})->Args({50, 1})->Args({25, 0})->Args({25, 1});

}  // namespace
}  // namespace switchopt
