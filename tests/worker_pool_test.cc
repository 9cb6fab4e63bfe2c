// WorkerPool: every item exactly once, slots in range and never shared by two threads of one loop, the
// slot limit honoured, nested loops finish, exceptions reach the caller, and the threads are reused.
#include "sim/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace switchopt {
namespace {

// Keeps an item busy long enough that the other threads of the pool join the loop.
void Busy() { std::this_thread::sleep_for(std::chrono::microseconds(200)); }

TEST(WorkerPoolTest, EveryItemRunsExactlyOnce) {
  WorkerPool pool(4);
  for (int count : {0, 1, 3, 1000}) {
    std::vector<std::atomic<int>> runs(count);
    pool.ParallelFor(count, 4, [&](int, int i) { ++runs[i]; });
    for (int i = 0; i < count; ++i) EXPECT_EQ(runs[i].load(), 1) << "item " << i << " of " << count;
  }
}

TEST(WorkerPoolTest, SlotsAreInRangeAndNeverSharedAtOnce) {
  WorkerPool pool(4);
  for (int max_slots : {1, 2, 4, 9}) {
    std::vector<std::atomic<int>> inside(4);
    std::atomic<bool> shared{false}, out_of_range{false};
    std::mutex mu;
    std::set<std::thread::id> threads;
    pool.ParallelFor(200, max_slots, [&](int slot, int) {
      if (slot < 0 || slot >= std::min(max_slots, 4)) {
        out_of_range = true;
        return;
      }
      if (++inside[slot] != 1) shared = true;
      {
        std::lock_guard<std::mutex> lock(mu);
        threads.insert(std::this_thread::get_id());
      }
      Busy();
      --inside[slot];
    });
    EXPECT_FALSE(out_of_range) << "max_slots " << max_slots;
    EXPECT_FALSE(shared) << "max_slots " << max_slots;
    EXPECT_LE(static_cast<int>(threads.size()), std::min(max_slots, 4)) << "max_slots " << max_slots;
    if (max_slots == 1) {
      EXPECT_EQ(threads.count(std::this_thread::get_id()), 1u) << "one slot: the caller runs it all";
    }
  }
}

TEST(WorkerPoolTest, LoopsUseThePoolsThreadsAndReuseThem) {
  WorkerPool pool(3);
  std::mutex mu;
  std::set<std::thread::id> seen;
  for (int round = 0; round < 20; ++round) {
    // Each of the two items waits until both have started: only a pool thread joining the caller lets the
    // loop finish (the timeout turns a pool that never helps into a failure, not a hang).
    std::atomic<int> arrived{0};
    std::atomic<bool> both{true};
    std::set<std::thread::id> round_threads;
    pool.ParallelFor(2, 2, [&](int, int) {
      ++arrived;
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (arrived < 2 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
      if (arrived < 2) both = false;
      std::lock_guard<std::mutex> lock(mu);
      round_threads.insert(std::this_thread::get_id());
      seen.insert(std::this_thread::get_id());
    });
    EXPECT_TRUE(both) << "round " << round << ": no pool thread joined the loop";
    EXPECT_EQ(round_threads.size(), 2u) << "round " << round;
  }
  // The caller and the pool's two threads, the same ones in every round: no thread started per loop.
  EXPECT_LE(seen.size(), 3u);
}

TEST(WorkerPoolTest, NestedLoopsFinishWithPerOuterSlotState) {
  WorkerPool pool(3);
  std::atomic<int> total{0};
  // Two outer items (the two arms of a trial), each running an inner loop on the same pool.
  pool.ParallelFor(2, 2, [&](int, int) {
    std::vector<std::atomic<int>> inside(2);
    std::atomic<bool> shared{false};
    pool.ParallelFor(50, 2, [&](int slot, int) {
      if (++inside[slot] != 1) shared = true;
      Busy();
      --inside[slot];
      ++total;
    });
    EXPECT_FALSE(shared);
  });
  EXPECT_EQ(total.load(), 100);
}

TEST(WorkerPoolTest, AnExceptionReachesTheCallerAfterRunningItemsFinish) {
  WorkerPool pool(2);
  constexpr int kItems = 1000;
  std::atomic<int> running{0}, started{0};
  EXPECT_THROW(pool.ParallelFor(kItems, 2,
                                [&](int, int i) {
                                  ++running;
                                  ++started;
                                  Busy();
                                  --running;
                                  if (i == 5) throw std::runtime_error("item 5");
                                }),
               std::runtime_error);
  EXPECT_EQ(running.load(), 0) << "ParallelFor returned while an item was still running";
  // Items 0-5 and whatever the other thread claimed while the exception unwound (a few: unwinding is slow
  // under the sanitizers); a loop that went on handing out items would start all 1000.
  EXPECT_LT(started.load(), kItems / 10) << "items kept being handed out after the exception";
  // The pool is still usable.
  std::atomic<int> n{0};
  pool.ParallelFor(10, 2, [&](int, int) { ++n; });
  EXPECT_EQ(n.load(), 10);
}

}  // namespace
}  // namespace switchopt
