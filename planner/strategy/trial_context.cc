#include "planner/strategy/trial_context.h"

#include "sim/wall_clock.h"

namespace switchopt {

double TrialRecorder::ElapsedMs() const {
  return MsSince(start_);
}

void TrialRecorder::ThrowIfStopped() const {
  if (stop_ && stop_->load(std::memory_order_relaxed)) throw TrialStopped();
}

void TrialRecorder::ConsiderCurrent(const SqpSolver& solver) {
  ThrowIfStopped();
  if (!has_best_ || solver.merit() < best_.terms.merit()) {
    best_ = Snapshot{solver.trajectory(), solver.target(), solver.terms(), iteration_};
    has_best_ = true;
    time_to_best_ms_ = ElapsedMs();
  }
}

void TrialRecorder::ResetBest(const SqpSolver& solver) {
  has_best_ = false;
  ConsiderCurrent(solver);
}

void TrialRecorder::OnStep(const StepResult& step, const SqpSolver& solver) {
  ThrowIfStopped();
  ++iteration_;
  history_.push_back({iteration_, ElapsedMs(), step.merit, step.cost, step.violation, solver.target().index});
  ConsiderCurrent(solver);
}

void TrialRecorder::OnSwitch(int from, int to, const std::string& kind) {
  ThrowIfStopped();
  switches_.push_back({iteration_, from, to, kind});
}

void TrialRecorder::Append(const TrialRecorder& part) {
  for (IterationRecord h : part.history_) {
    h.iteration += iteration_;
    history_.push_back(h);
  }
  for (SwitchRecord s : part.switches_) {
    s.iteration += iteration_;
    switches_.push_back(s);
  }
  if (part.has_best_ && (!has_best_ || part.best_.terms.merit() < best_.terms.merit())) {
    best_ = part.best_;
    best_.step += iteration_;
    has_best_ = true;
    time_to_best_ms_ = part.time_to_best_ms_;
  }
  iteration_ += part.iteration_;
}

GraspTarget TrialContext::Target(int candidate) const {
  GraspTarget t;
  t.index = grasps.grasps.at(candidate).index;
  t.T_world_grasp = grasps.WorldGrasp(candidate);
  t.T_world_standoff = grasps.WorldStandoff(candidate);
  t.opening_m = grasps.grasps.at(candidate).opening_m;
  return t;
}

Trajectory TrialContext::Seed(int candidate) {
  const IkSolution& s = ik.Get(candidate);
  return InterpolateSeed(options.problem, world.start_configuration(), s.q_standoff, s.q_grasp, grasps.grasps[candidate].opening_m);
}

}  // namespace switchopt
