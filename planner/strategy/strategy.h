// Strategy: how a method handles the grasp targets (paper §III-C). Strategies talk to the solver only
// through its step-by-step interface and leave their trace in ctx.recorder.
#pragma once

#include <memory>
#include <string>

#include "planner/strategy/trial_context.h"

namespace switchopt {

class Strategy {
 public:
  virtual ~Strategy() = default;
  // Runs the method from the initial target ctx.candidate_order.front() (reachable) to its own stopping
  // rule. Returns the termination reason. The trial's answer is ctx.recorder.best().
  virtual std::string Run(TrialContext& ctx) = 0;
  // Whether the trial's path repair (TrialOptions::repair_rounds, SQP steps) may continue from the answer:
  // not for the sampling-based peers, whose answer is the planner's own.
  virtual bool RepairsPath() const { return true; }
  // Whether the method's own work spreads over the trial's threads (independent solves): then a dual-arm
  // trial runs its arms in turn with all threads each rather than at once on half each (arm_schedule.h).
  virtual bool SpreadsOverThreads() const { return false; }
};

// Single-Goal TrajOpt: the initial target, optimized until stagnation.
class SingleGoalStrategy : public Strategy {
 public:
  std::string Run(TrialContext& ctx) override;
};

// Multi-Goal TrajOpt (random sequential): at stagnation, restart from scratch toward the next reachable
// candidate of the seeded order, until every candidate has been tried; the best result is kept. The
// targets share nothing, so with ctx.threads() > 1 they are solved concurrently (one SqpSolver per
// worker of ctx.pool, every IK computed first) and recorded in the seeded order afterwards: the same
// steps, switches, best and solve counters as one thread gives. time_to_best_ms is then the wall time
// at which the final best state was computed (a later target's may be computed before an earlier one
// ends), and the history's wall_ms need not increase from one target to the next.
class MultiGoalStrategy : public Strategy {
 public:
  std::string Run(TrialContext& ctx) override;
  bool SpreadsOverThreads() const override { return true; }
};

}  // namespace switchopt
