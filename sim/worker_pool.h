// WorkerPool: the one set of threads a trial (or a bench) runs its parallel loops on, created once and
// reused at every loop (the IK prefetch, SwitchOpt's candidate scoring at each decision point, the two arms
// of a trial, the trials of a bench), instead of threads started and joined per loop.
//
// ParallelFor(count, max_slots, fn) calls fn(slot, item) once for every item in [0, count). A slot is a
// participant of that one loop: the calling thread is always slot 0, and at most max_slots threads take
// part, each with its own slot in [0, max_slots). Callers keep per-slot state (a GraspIk, a
// TrajectoryEvaluator) in a vector indexed by slot: no two threads ever use the same slot of one loop at
// the same time. Which thread gets which item is not fixed, so fn's result must depend on the item only
// (every use in the project writes item-indexed results).
//
// Nesting is allowed and cannot deadlock: a loop started inside fn is run by its caller (slot 0 of the
// inner loop) plus whatever pool threads are idle, and a caller only waits for items already running.
// An exception thrown by fn stops the loop from handing out further items; the first one is rethrown by
// ParallelFor after every running item has finished.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace switchopt {

class WorkerPool {
 public:
  // threads participants in all: the caller plus threads - 1 background threads (less than 1 is taken
  // as 1; "0 = all cores" is the callers' to resolve, e.g. TrialOptions::ResolvedThreads).
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return size_; }  // participants a loop can have at most (callers included)
  void ParallelFor(int count, int max_slots, const std::function<void(int slot, int item)>& fn);

 private:
  struct Loop;
  void WorkerMain();
  Loop* OpenLoop();  // a loop with items left and a free slot, or nullptr; mu_ held
  static void RunItems(Loop& loop, int slot);

  int size_;
  std::mutex mu_;
  std::condition_variable work_cv_;  // a loop was opened, or the pool stops
  std::condition_variable done_cv_;  // a participant left a loop
  std::deque<Loop*> loops_;          // loops that may still take participants
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace switchopt
