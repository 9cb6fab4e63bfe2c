#include "planner/trial/arm_schedule.h"

#include <algorithm>
#include <chrono>

#include "planner/strategy/trial_context.h"
#include "planner/trial/trial.h"
#include "sim/wall_clock.h"

namespace switchopt {
namespace {

// Runs arm k into *out, turning what it throws into its status.
void RunArm(const ArmRun& run, int k, const std::atomic<bool>* stop, int threads,
            std::chrono::steady_clock::time_point schedule_start, ArmOutcome* out) {
  const auto start = std::chrono::steady_clock::now();
  out->start_ms = MsBetween(schedule_start, start);
  try {
    out->result = run(k, stop, threads);
    out->status = kArmPlanned;
  } catch (const TrialStopped&) {
    out->status = kArmNotNeeded;
  } catch (const NoReachableGrasp& e) {
    out->status = kArmNoReachableGrasp;
    out->error = e.what();
  } catch (const std::exception& e) {
    out->status = kArmError;
    out->error = e.what();
    out->failure = std::current_exception();
  } catch (...) {
    out->status = kArmError;
    out->error = "unknown exception";
    out->failure = std::current_exception();
  }
  out->own_ms = MsSince(start);
}

}  // namespace

std::vector<ArmOutcome> ScheduleArms(int count, const std::string& rule, double enough_merit, int threads,
                                     WorkerPool& pool, const ArmRun& run, bool in_turn) {
  const bool ranked = rule == "ranked";
  const bool concurrent = count > 1 && threads >= 2 && !in_turn;
  const int per_arm_threads = concurrent ? std::max(1, threads / count) : threads;
  std::vector<ArmOutcome> out(count);
  std::atomic<bool> first_enough{false};
  const auto start = std::chrono::steady_clock::now();
  auto run_arm = [&](int k) {
    if (ranked && k > 0 && first_enough.load()) {  // in turn: never started
      out[k].status = kArmNotNeeded;
      return;
    }
    RunArm(run, k, ranked && k > 0 ? &first_enough : nullptr, per_arm_threads, start, &out[k]);
    const std::optional<TrialResult>& r = out[k].result;
    if (ranked && k == 0 && r && r->success && r->best_merit <= enough_merit) first_enough = true;
  };
  if (concurrent) {
    pool.ParallelFor(count, count, [&](int, int k) { run_arm(k); });
  } else {
    for (int k = 0; k < count; ++k) run_arm(k);
  }
  if (first_enough.load())  // an arm that happened to finish beside the first one is not needed either
    for (int k = 1; k < count; ++k) {
      out[k].status = kArmNotNeeded;
      out[k].result.reset();
      out[k].failure = nullptr;
    }
  return out;
}

double AnswerKnownMs(const std::vector<ArmOutcome>& outcomes) {
  double known = 0;
  for (const ArmOutcome& o : outcomes)
    if (o.status != kArmNotNeeded) known = std::max(known, o.start_ms + (o.result ? o.result->time_to_finish_ms : o.own_ms));
  return known;
}

}  // namespace switchopt
