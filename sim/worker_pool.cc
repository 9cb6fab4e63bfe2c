#include "sim/worker_pool.h"

#include <algorithm>
#include <atomic>
#include <exception>

namespace switchopt {

struct WorkerPool::Loop {
  const std::function<void(int, int)>* fn = nullptr;
  int count = 0, max_slots = 1;
  std::atomic<int> next{0};  // the next item to hand out
  int slots_taken = 1;       // slot 0 is the caller's; guarded by mu_
  int helpers = 0;           // pool threads inside RunItems; guarded by mu_
  std::mutex error_mu;
  std::exception_ptr error;  // the first exception fn threw
};

WorkerPool::WorkerPool(int threads)
    : size_(std::max(1, threads)) {
  for (int t = 1; t < size_; ++t) threads_.emplace_back([this] { WorkerMain(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
  }
  work_cv_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::RunItems(Loop& loop, int slot) {
  for (int i; (i = loop.next++) < loop.count;) {
    try {
      (*loop.fn)(slot, i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(loop.error_mu);
      if (!loop.error) loop.error = std::current_exception();
      loop.next = loop.count;  // hand out nothing more
    }
  }
}

WorkerPool::Loop* WorkerPool::OpenLoop() {
  for (Loop* loop : loops_)
    if (loop->slots_taken < loop->max_slots && loop->next < loop->count) return loop;
  return nullptr;
}

void WorkerPool::WorkerMain() {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    Loop* loop = nullptr;
    work_cv_.wait(lock, [&] { return stopping_ || (loop = OpenLoop()) != nullptr; });
    if (stopping_) return;
    const int slot = loop->slots_taken++;
    ++loop->helpers;
    lock.unlock();
    RunItems(*loop, slot);
    lock.lock();
    --loop->helpers;
    done_cv_.notify_all();
  }
}

void WorkerPool::ParallelFor(int count, int max_slots, const std::function<void(int slot, int item)>& fn) {
  if (count <= 0) return;
  Loop loop;
  loop.fn = &fn;
  loop.count = count;
  loop.max_slots = std::clamp(max_slots, 1, std::min(size_, count));
  if (loop.max_slots > 1) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      loops_.push_back(&loop);
    }
    work_cv_.notify_all();
  }
  RunItems(loop, 0);
  if (loop.max_slots > 1) {
    // Every item is handed out: close the loop to newcomers, then wait for the helpers still running one.
    std::unique_lock<std::mutex> lock(mu_);
    loops_.erase(std::find(loops_.begin(), loops_.end(), &loop));
    done_cv_.wait(lock, [&] { return loop.helpers == 0; });
  }
  if (loop.error) std::rethrow_exception(loop.error);
}

}  // namespace switchopt
