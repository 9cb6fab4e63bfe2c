// IkCache: the grasp and standoff IK of one trial's grasp candidates, computed on demand and kept.
//
// Random IK seeds derive from (trial_seed, the candidate's GraspCandidate::index) only, so a result does
// not depend on which candidates were asked for before it, nor on Prefetch's threads. Not thread-safe:
// one trial (one thread) owns the cache; Prefetch parallelises internally and returns when done.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "planner/grasp/grasp.h"
#include "planner/grasp/grasp_ik.h"
#include "sim/worker_pool.h"

namespace switchopt {

class IkCache {
 public:
  // Keeps references to `world` and `grasps`: both must outlive the cache. Throws std::invalid_argument
  // for invalid options or margins, or if the grasp set's object is not in the world.
  IkCache(const World& world, const GraspSet& grasps, const CollisionMargins& margins, IkOptions options,
          uint64_t trial_seed);
  ~IkCache();

  // IK of grasps.grasps[i] (0 <= i < size()); computed on first use. Throws std::out_of_range.
  const IkSolution& Get(int i);
  // Computes the missing ones among `indices` on `pool`, with up to `slots` threads (each its own GraspIk,
  // kept for the next call).
  void Prefetch(const std::vector<int>& indices, WorkerPool& pool, int slots);

  // True when the IK of grasps.grasps[i] was computed and failed (no IK is computed here).
  bool KnownUnreachable(int i) const { return results_.at(i) && !results_.at(i)->reachable; }
  int computed() const { return computed_; }
  // Wall-clock ms spent computing IK so far: Get's misses and whole Prefetch calls (with their threads).
  double ms() const { return ms_; }
  int size() const { return static_cast<int>(results_.size()); }

 private:
  IkSolution Compute(GraspIk& solver, int i) const;

  const World& world_;
  const GraspSet& grasps_;
  CollisionMargins margins_;
  IkOptions options_;
  uint64_t trial_seed_;
  std::vector<std::unique_ptr<GraspIk>> solvers_;  // [0]: Get's and Prefetch's caller's; one per slot
  std::vector<std::optional<IkSolution>> results_;
  int computed_ = 0;
  double ms_ = 0;
};

}  // namespace switchopt
