#include "planner/trial/arm_trial.h"

#include <algorithm>
#include <exception>
#include <numeric>

#include "planner/trial/make_strategy.h"

namespace switchopt {
namespace {

ArmSummary Summary(Arm arm, int rank, const ArmOutcome& o) {
  ArmSummary s;
  s.arm = ArmName(arm);
  s.status = o.status;
  s.rank = rank;
  s.error = o.error;
  s.time_to_finish_ms = o.own_ms;  // without an answer: how long it ran (an unreachable arm: its IK)
  if (!o.result) return s;
  const TrialResult& r = *o.result;
  s.success = r.success;
  s.best_merit = r.best_merit;
  s.time_to_best_ms = r.time_to_best_ms;
  s.time_to_finish_ms = r.time_to_finish_ms;  // the strategy's own end (path check excluded), as RunTrial
  s.iterations = r.iterations;
  s.termination = r.termination;
  s.ik_computed = r.reachable_checked;
  s.ik_ms = r.ik_ms;
  s.decision_points = r.decision_points;
  s.candidate_evaluations = r.candidate_evaluations;
  s.candidate_eval_ms = r.candidate_eval_ms;
  s.solve = r.solve;
  return s;
}

// The kept outcome (index into rank order): the first arm's success, else the better answer, the
// earlier-ranked on a tie; -1 if no arm planned.
int KeptOutcome(const std::vector<ArmOutcome>& outcomes) {
  int kept = -1;
  for (int k = 0; k < static_cast<int>(outcomes.size()); ++k) {
    const ArmOutcome& o = outcomes[k];
    if (o.status != kArmPlanned) continue;
    if (kept < 0 || BetterAnswer(*o.result, *outcomes[kept].result)) kept = k;
  }
  return kept;
}

// The arms in the arm rule's order: nearer shoulder first, the given (right, left) order on a tie.
std::vector<Arm> RankArms(const TrialWorlds& worlds, std::vector<Arm> arms, const GraspSet& grasps) {
  std::vector<std::pair<double, Arm>> by_distance;
  for (Arm arm : arms) by_distance.emplace_back(ShoulderToGraspsMedianM(worlds.Get(arm), grasps), arm);
  std::stable_sort(by_distance.begin(), by_distance.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t k = 0; k < arms.size(); ++k) arms[k] = by_distance[k].second;
  return arms;
}

}  // namespace

std::vector<Arm> ArmsOf(const std::string& arm_option) {
  if (arm_option == "both") return {Arm::kRight, Arm::kLeft};
  return {ParseArm(arm_option)};
}

TrialWorlds::TrialWorlds(const std::string& scene_path, const std::string& arm_option, double query_distance_m)
    : arms_(ArmsOf(arm_option)) {
  const RobotDescription robot = LoadRobotDescription(DefaultUrdfPath());
  for (Arm arm : arms_) {
    auto world = std::make_unique<World>(robot, scene_path, arm);
    world->SetQueryDistance(query_distance_m);  // before it is shared: not thread-safe
    (arm == Arm::kRight ? right_ : left_) = std::move(world);
  }
}

const World& TrialWorlds::Get(Arm arm) const {
  const std::unique_ptr<World>& w = arm == Arm::kRight ? right_ : left_;
  if (!w) throw std::invalid_argument(std::string("no World loaded for the ") + ArmName(arm) + " arm");
  return *w;
}

double ShoulderToGraspsMedianM(const World& world, const GraspSet& grasps) {
  if (grasps.grasps.empty()) throw std::invalid_argument("ShoulderToGraspsMedianM: no grasps");
  const int shoulder = mj_name2id(world.model(), mjOBJ_BODY, world.group().shoulder_link.c_str());
  if (shoulder < 0) throw std::runtime_error("robot model has no body " + world.group().shoulder_link);
  MjDataPtr d = world.NewData();
  mj_kinematics(world.model(), d.get());
  const Eigen::Vector3d p_shoulder(d->xpos + 3 * shoulder);
  std::vector<double> distance;
  for (size_t i = 0; i < grasps.grasps.size(); ++i) distance.push_back((grasps.WorldGrasp(i).position - p_shoulder).norm());
  const auto mid = distance.begin() + distance.size() / 2;
  std::nth_element(distance.begin(), mid, distance.end());
  return *mid;
}

bool BetterAnswer(const TrialResult& a, const TrialResult& b) {
  if (a.success != b.success) return a.success;
  return a.best_merit < b.best_merit;
}

TrialResult ArmTrialAnswer(const std::vector<Arm>& ranked_arms, const std::vector<ArmOutcome>& outcomes) {
  if (ranked_arms.size() != outcomes.size()) throw std::invalid_argument("ArmTrialAnswer: one outcome per arm");
  std::vector<int> by_arm(outcomes.size());  // ranks in the order right, left
  std::iota(by_arm.begin(), by_arm.end(), 0);
  std::sort(by_arm.begin(), by_arm.end(), [&](int a, int b) { return ranked_arms[a] < ranked_arms[b]; });
  const int kept = KeptOutcome(outcomes);
  if (kept < 0) {
    for (const ArmOutcome& o : outcomes)
      if (o.failure) std::rethrow_exception(o.failure);
    std::string why;
    for (int k : by_arm) why += (why.empty() ? "" : "; ") + std::string(ArmName(ranked_arms[k])) + " arm: " + outcomes[k].error;
    throw NoReachableGrasp(why);
  }
  // The kept arm's times move onto the trial's clock; the answer is known when the last needed arm ends.
  TrialResult r = *outcomes[kept].result;
  r.time_to_best_ms += outcomes[kept].start_ms;
  for (IterationRecord& it : r.history) it.wall_ms += outcomes[kept].start_ms;
  r.time_to_finish_ms = AnswerKnownMs(outcomes);
  r.arms.clear();
  for (int k : by_arm) r.arms.push_back(Summary(ranked_arms[k], k, outcomes[k]));
  return r;
}

TrialResult RunArmTrial(const TrialWorlds& worlds, const TrialOptions& options) {
  // The same for either arm. TrialGraspSet validates the options first.
  return RunArmTrial(worlds, options, TrialGraspSet(worlds.Get(ArmsOf(options.arm).front()), options));
}

TrialResult RunArmTrial(const TrialWorlds& worlds, const TrialOptions& options, const GraspSet& grasps) {
  if (const std::string e = options.Validate(); !e.empty()) throw std::invalid_argument(e);
  const std::vector<Arm> ranked_arms = RankArms(worlds, ArmsOf(options.arm), grasps);
  // One pool for the whole trial; with two arms and >= 2 threads the arms run at once, each using half.
  const int threads = options.ResolvedThreads();
  WorkerPool pool(threads);
  const bool in_turn = MakeStrategy(options.method)->SpreadsOverThreads();
  const std::vector<ArmOutcome> outcomes =
      ScheduleArms(static_cast<int>(ranked_arms.size()), options.arm_rule, options.arm_enough_merit, threads, pool,
                   [&](int k, const std::atomic<bool>* stop, int arm_threads) {
                     TrialOptions per_arm = options;
                     per_arm.threads = arm_threads;
                     return RunTrialOnGrasps(worlds.Get(ranked_arms[k]), per_arm, grasps,
                                             std::chrono::steady_clock::now(), pool, stop);
                   },
                   in_turn);
  return ArmTrialAnswer(ranked_arms, outcomes);
}

}  // namespace switchopt
