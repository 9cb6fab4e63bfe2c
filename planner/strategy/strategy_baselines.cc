#include <algorithm>
#include <memory>
#include <vector>

#include "planner/strategy/strategy.h"

namespace switchopt {

std::string SingleGoalStrategy::Run(TrialContext& ctx) {
  const int target = ctx.candidate_order.front();
  ctx.solver.Init(ctx.Target(target), ctx.Seed(target));
  ctx.recorder.ConsiderCurrent(ctx.solver);
  return ctx.solver.SolveUntilStagnation([&](const StepResult& r) { ctx.recorder.OnStep(r, ctx.solver); }).termination;
}

namespace {

// One target's solve from scratch, recorded apart from the trial (on its clock and stop flag).
struct TargetRun {
  TrialRecorder record;
  SolveSummary summary;
};

// Restarts `solver` toward `candidate` (reachable, its IK computed) and optimizes until stagnation.
TargetRun RunTarget(TrialContext& ctx, SqpSolver& solver, int candidate) {
  TargetRun run{ctx.recorder.Part(), {}};
  solver.Init(ctx.Target(candidate), ctx.Seed(candidate));
  run.record.ConsiderCurrent(solver);
  run.summary = solver.SolveUntilStagnation([&](const StepResult& r) { run.record.OnStep(r, solver); });
  return run;
}

// Appends a target's run to the trial in the seeded order: the restart switch from the previous target
// (grasp positions; -1 for the first), then its steps.
void AppendTarget(TrialContext& ctx, int previous, int candidate, const TargetRun& run) {
  if (previous >= 0) ctx.recorder.OnSwitch(ctx.grasps.grasps[previous].index, ctx.grasps.grasps[candidate].index, "restart");
  ctx.recorder.Append(run.record);
  ctx.last_solve = run.summary;
}

}  // namespace

// The targets are independent (each starts from its own seed with a fresh trust region and penalty, and
// SqpSolver::Init leaves nothing of the previous target), so with threads they are solved concurrently,
// one solver per worker, and appended in the seeded order afterwards: the same steps, switches and best
// as one after the other (the best is the first state of the order with the lowest merit either way).
std::string MultiGoalStrategy::Run(TrialContext& ctx) {
  const int slots = std::min(ctx.threads(), ctx.pool.size());
  if (slots <= 1) {  // IK on demand, each target appended as soon as it is solved
    int previous = -1;
    for (int candidate : ctx.candidate_order) {
      if (!ctx.ik.Get(candidate).reachable) continue;
      AppendTarget(ctx, previous, candidate, RunTarget(ctx, ctx.solver, candidate));
      previous = candidate;
    }
    return "all_targets_tried";
  }
  // Every IK first (the cache is not thread-safe; the same IK is computed either way), then the solves.
  ctx.recorder.ThrowIfStopped();
  ctx.ik.Prefetch(ctx.candidate_order, ctx.pool, slots);
  std::vector<int> targets;
  for (int candidate : ctx.candidate_order)
    if (ctx.ik.Get(candidate).reachable) targets.push_back(candidate);
  std::vector<std::unique_ptr<SqpSolver>> solvers(slots);  // slot 0 uses ctx.solver
  std::vector<std::optional<TargetRun>> runs(targets.size());
  ctx.pool.ParallelFor(static_cast<int>(targets.size()), slots, [&](int slot, int k) {
    if (slot > 0 && !solvers[slot])
      solvers[slot] = std::make_unique<SqpSolver>(ctx.world, ctx.options.problem, ctx.options.sqp, ctx.options.object);
    runs[k] = RunTarget(ctx, slot == 0 ? ctx.solver : *solvers[slot], targets[k]);
  });
  for (size_t k = 0; k < targets.size(); ++k) AppendTarget(ctx, k == 0 ? -1 : targets[k - 1], targets[k], *runs[k]);
  for (const auto& s : solvers)
    if (s) ctx.other_solvers = ctx.other_solvers.Plus(s->statistics());
  return "all_targets_tried";
}
}  // namespace switchopt
