#include "planner/grasp/ik_cache.h"

#include <algorithm>
#include <stdexcept>

#include "sim/wall_clock.h"

namespace switchopt {

IkCache::IkCache(const World& world, const GraspSet& grasps, const CollisionMargins& margins, IkOptions options,
                 uint64_t trial_seed)
    : world_(world), grasps_(grasps), margins_(margins), options_(options), trial_seed_(trial_seed),
      results_(grasps.grasps.size()) {
  solvers_.push_back(std::make_unique<GraspIk>(world, margins, grasps.object, options));
}

IkCache::~IkCache() = default;

IkSolution IkCache::Compute(GraspIk& solver, int i) const {
  const uint64_t key = trial_seed_ * 0x100000001b3ULL ^ static_cast<uint64_t>(grasps_.grasps[i].index);
  return solver.SolveGrasp(grasps_.WorldGrasp(i), grasps_.WorldStandoff(i), grasps_.grasps[i].opening_m, key);
}

const IkSolution& IkCache::Get(int i) {
  if (i < 0 || i >= size()) throw std::out_of_range("IkCache: candidate " + std::to_string(i) + " out of range");
  if (!results_[i]) {
    const WallClock::time_point t0 = WallClock::now();
    results_[i] = Compute(*solvers_[0], i);
    ++computed_;
    ms_ += MsSince(t0);
  }
  return *results_[i];
}

void IkCache::Prefetch(const std::vector<int>& indices, WorkerPool& pool, int slots) {
  std::vector<int> todo;
  for (int i : indices) {
    if (i < 0 || i >= size()) throw std::out_of_range("IkCache: candidate " + std::to_string(i) + " out of range");
    if (!results_[i] && std::find(todo.begin(), todo.end(), i) == todo.end()) todo.push_back(i);
  }
  if (todo.empty()) return;
  const WallClock::time_point t0 = WallClock::now();
  slots = std::clamp(slots, 1, static_cast<int>(todo.size()));
  while (static_cast<int>(solvers_.size()) < slots)
    solvers_.push_back(std::make_unique<GraspIk>(world_, margins_, grasps_.object, options_));
  // Each result slot is written by exactly one item; the vector itself is never resized meanwhile.
  pool.ParallelFor(static_cast<int>(todo.size()), slots,
                   [&](int slot, int k) { results_[todo[k]] = Compute(*solvers_[slot], todo[k]); });
  computed_ += static_cast<int>(todo.size());
  ms_ += MsSince(t0);
}

}  // namespace switchopt
