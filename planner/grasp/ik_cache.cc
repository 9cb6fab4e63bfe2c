#include "planner/grasp/ik_cache.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>

namespace switchopt {

IkCache::IkCache(const World& world, const GraspSet& grasps, const CollisionMargins& margins, IkOptions options,
                 uint64_t trial_seed)
    : world_(world), grasps_(grasps), margins_(margins), options_(options), trial_seed_(trial_seed),
      solver_(std::make_unique<IkSolver>(world, margins, grasps.object, options)), results_(grasps.grasps.size()) {}

IkCache::~IkCache() = default;

IkSolution IkCache::Compute(IkSolver& solver, int i) const {
  const uint64_t key = trial_seed_ * 0x100000001b3ULL ^ static_cast<uint64_t>(grasps_.grasps[i].index);
  return solver.SolveGrasp(grasps_.WorldGrasp(i), grasps_.WorldStandoff(i), grasps_.grasps[i].opening_m, key);
}

const IkSolution& IkCache::Get(int i) {
  if (i < 0 || i >= size()) throw std::out_of_range("IkCache: candidate " + std::to_string(i) + " out of range");
  if (!results_[i]) {
    results_[i] = Compute(*solver_, i);
    ++computed_;
  }
  return *results_[i];
}

void IkCache::Prefetch(const std::vector<int>& indices, int threads) {
  std::vector<int> todo;
  for (int i : indices) {
    if (i < 0 || i >= size()) throw std::out_of_range("IkCache: candidate " + std::to_string(i) + " out of range");
    if (!results_[i] && std::find(todo.begin(), todo.end(), i) == todo.end()) todo.push_back(i);
  }
  if (todo.empty()) return;
  const int n = std::clamp(threads, 1, static_cast<int>(todo.size()));
  if (n == 1) {
    for (int i : todo) Get(i);
    return;
  }
  // Each slot is written by exactly one worker; the vector itself is never resized meanwhile.
  std::atomic<size_t> next{0};
  auto work = [&](IkSolver* solver) {
    for (size_t k = next++; k < todo.size(); k = next++) results_[todo[k]] = Compute(*solver, todo[k]);
  };
  std::vector<std::unique_ptr<IkSolver>> solvers;
  for (int t = 1; t < n; ++t) solvers.push_back(std::make_unique<IkSolver>(world_, margins_, grasps_.object, options_));
  std::vector<std::thread> pool;
  for (auto& s : solvers) pool.emplace_back(work, s.get());
  work(solver_.get());
  for (auto& t : pool) t.join();
  computed_ += static_cast<int>(todo.size());
}

}  // namespace switchopt
