#include "planner/trial/trial.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "planner/grasp/grasp_file.h"
#include "planner/ompl/ompl_strategy.h"
#include "planner/path/path_check.h"
#include "planner/path/path_metrics.h"
#include "sim/seeded_stream.h"
#include "planner/trial/make_strategy.h"

namespace switchopt {

std::vector<int> CandidateOrder(uint64_t scene_key, const std::string& object, uint64_t seed, int count) {
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(MixSeed(MixSeed(scene_key, HashString(object)), seed));
  SeededShuffle(&order, rng);
  return order;
}

uint64_t SceneKey(const TrialOptions& options, const World& world) {
  return options.scene_file.empty() ? static_cast<uint64_t>(options.scene) : HashString(world.scene_hash());
}

std::string TrialScenePath(const TrialOptions& options) {
  return options.scene_file.empty() ? ScenePath(options.scene) : options.scene_file;
}

namespace {

std::string SceneName(const TrialOptions& o) {
  return o.scene_file.empty() ? std::to_string(o.scene) : "'" + o.scene_file + "'";
}

// Moves the first reachable candidate of `order` to the front; throws NoReachableGrasp if there is none
// (and TrialStopped once the recorder's stop flag is set: an unreachable arm computes every IK here).
void PutInitialTargetFirst(IkCache& ik, const TrialOptions& o, const TrialRecorder& rec, std::vector<int>* order) {
  for (size_t i = 0; i < order->size(); ++i) {
    rec.ThrowIfStopped();
    if (ik.Get((*order)[i]).reachable) {
      std::rotate(order->begin(), order->begin() + i, order->begin() + i + 1);
      return;
    }
  }
  throw NoReachableGrasp("no reachable grasp candidate for " + o.object + " in scene " + SceneName(o) +
                         " (" + std::to_string(order->size()) + " candidates failed IK)");
}

}  // namespace

// Path repair: see TrialOptions::repair_rounds and trial.h.
int RepairPath(const TrialOptions& o, TrialRecorder& rec, SqpSolver& solver) {
  int rounds = 0;
  for (; rounds < o.repair_rounds; ++rounds) {
    const Snapshot best = rec.best();
    const PathCheck check = CheckPath(solver.evaluator(), best.x);
    if (check.collision_free) break;
    for (const auto& [segment, t] : check.collisions)  // t = 0 or 1 is a waypoint: constrained already
      if (t > 0.0 && t < 1.0) solver.evaluator().AddSegmentSample(segment, t);
    solver.Init(best.target, best.x);
    rec.ResetBest(solver);  // the old best violates the new constraint: judge on the repaired problem
    solver.SolveUntilStagnation([&](const StepResult& s) { rec.OnStep(s, solver); });
  }
  return rounds;
}

namespace {

void FillOutcome(const TrialOptions& o, TrialRecorder& rec, SqpSolver& solver, TrialResult* r) {
  const Snapshot& best = rec.best();
  r->best_merit = best.terms.merit();
  r->final_merit = best.terms.merit();
  r->final_target = best.target.index;
  r->final_opening_m = best.target.opening_m;
  r->trajectory = best.x;
  r->time_to_best_ms = rec.time_to_best_ms();
  r->iterations = rec.iterations();
  r->history = std::move(rec.history());
  r->switches = std::move(rec.switches());
  const PathCheck check = CheckPath(solver.evaluator(), best.x);
  r->collision_free = check.collision_free;
  r->min_distance_m = check.min_distance_m;
  r->first_collision = check.first_collision;
  r->success = r->final_merit <= o.success_merit && check.collision_free;
  const PathMetrics metrics = MeasurePath(solver.evaluator().world(), best.x);
  r->joint_path_length = metrics.joint_length;
  r->cartesian_path_length_m = metrics.cartesian_length_m;
  r->max_joint_jerk = metrics.max_joint_jerk;
  r->joint_turning_rad = metrics.joint_turning_rad;
}

// The trial's solve summary: every solver's counters, and the last solve (a path repair's when one ran,
// it runs on ctx.solver; else the strategy's).
SolveRecord SolveRecordOf(const TrialContext& ctx, bool repaired) {
  const SolveSummary& last = !repaired && ctx.last_solve ? *ctx.last_solve : ctx.solver.last_solve();
  return {last.termination, last.message, ctx.solver.statistics().Plus(ctx.other_solvers)};
}

}  // namespace

GraspSet TrialGraspSet(const World& world, const TrialOptions& options) {
  if (const std::string e = options.Validate(); !e.empty()) throw std::invalid_argument(e);
  world.ObjectBody(options.object);  // unknown object: std::invalid_argument naming the scene's objects
  if (!options.grasp_file.empty())
    return LoadTrialGraspFile(world, options.grasp_file, options.object, options.standoff_m, options.grasps);
  GraspGeneratorOptions gen;
  gen.count = options.grasps;
  gen.seed = options.grasp_seed;
  // The grasp set carries the standoff that the costs, the seed IK and the candidates' standoff poses use
  // (GraspSet::WorldStandoff), so --standoff-m drives all of them through it.
  gen.standoff_m = options.standoff_m;
  std::string why_none;
  GraspSet set = GenerateGrasps(world, options.object, gen, &why_none);
  if (set.grasps.empty())
    throw NoReachableGrasp("no grasp candidate for " + options.object + " in scene " + SceneName(options) +
                           ": " + why_none);
  return set;
}

std::string GraspSetKey(const TrialOptions& o) {
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, "|%d|%llu|%.17g|", o.grasps, static_cast<unsigned long long>(o.grasp_seed),
                o.standoff_m);
  return o.object + numbers + o.grasp_file;
}

TrialResult RunTrial(const World& world, const TrialOptions& options) {
  return RunTrial(world, options, TrialGraspSet(world, options));
}

TrialResult RunTrial(const World& world, const TrialOptions& options, const GraspSet& grasps) {
  WorkerPool pool(options.ResolvedThreads());
  return RunTrialOnGrasps(world, options, grasps, std::chrono::steady_clock::now(), pool);
}

TrialResult RunTrialOnGrasps(const World& world, const TrialOptions& options, const GraspSet& grasps,
                             std::chrono::steady_clock::time_point start, WorkerPool& pool,
                             const std::atomic<bool>* stop) {
  if (const std::string e = options.Validate(); !e.empty()) throw std::invalid_argument(e);
  // The standoff and grasp configurations are final-approach waypoints: their clearances are IK's.
  IkCache ik(world, grasps, options.problem.margins.FinalApproach(), options.ik, options.seed);
  TrialResult r;
  r.arm = ArmName(world.group().arm);
  r.scene = options.scene;
  r.scene_file = world.scene_file_name();
  r.scene_hash = world.scene_hash();
  r.grasp_file = grasps.source_file;
  r.grasp_hash = grasps.source_hash;
  r.object = options.object;
  r.method = options.method;
  r.seed = static_cast<long>(options.seed);
  r.grasps = static_cast<int>(grasps.grasps.size());
  r.grasp_seed = options.grasp_seed;
  for (size_t i = 0; i < grasps.grasps.size(); ++i) r.grasp_positions_world.push_back(grasps.WorldGrasp(i).position);
  std::vector<int> order = CandidateOrder(SceneKey(options, world), options.object, options.seed, r.grasps);
  TrialRecorder recorder(start, stop);
  PutInitialTargetFirst(ik, options, recorder, &order);

  SqpSolver solver(world, options.problem, options.sqp, options.object);
  std::mt19937_64 rng(MixSeed(options.seed, HashString("strategy")));
  TrialContext ctx{world, grasps, ik, solver, recorder, rng, options, pool, order};
  r.initial_target = grasps.grasps[order.front()].index;
  r.initial_trajectory = ctx.Seed(order.front());
  const std::unique_ptr<Strategy> strategy = MakeStrategy(options.method);
  r.termination = strategy->Run(ctx);
  const int rounds = strategy->RepairsPath() ? RepairPath(options, recorder, solver) : 0;
  if (rounds > 0) r.termination += "+repair" + std::to_string(rounds);
  r.time_to_finish_ms = recorder.ElapsedMs();
  r.reachable_checked = ik.computed();
  r.ik_ms = ik.ms();
  r.decision_points = ctx.decision_points;
  r.candidate_evaluations = ctx.candidate_evaluations;
  r.candidate_eval_ms = ctx.candidate_eval_ms;
  if (const auto* peer = dynamic_cast<const OmplPeerStrategy*>(strategy.get())) r.ompl = peer->record();
  r.solve = SolveRecordOf(ctx, rounds > 0);
  FillOutcome(options, recorder, solver, &r);
  return r;
}

}  // namespace switchopt
