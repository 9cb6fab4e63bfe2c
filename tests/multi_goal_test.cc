// Multi-Goal TrajOpt (paper §III-C, random sequential): every reachable target of the seeded order solved
// from scratch, the best kept; with threads its independent per-target solves run concurrently and must
// give the run one thread gives, in the same order.
#include <gtest/gtest.h>

#include <set>

#include "planner/trial/arm_trial.h"
#include "planner/trial/trial.h"
#include "tests/sanitizer_pass.h"
#include "tests/shared_grasp_trials.h"

namespace switchopt {
namespace {

class MultiGoalTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = World::Load(10).release();
    world_->SetQueryDistance(ProblemOptions{}.query_distance_m);
    trials_ = new testing::SharedGraspTrials(*world_, Small(1));
  }
  static void TearDownTestSuite() {
    delete trials_;
    delete world_;
  }
  // The suite's trials share one grasp set (tests/shared_grasp_trials.h).
  static TrialResult Run(const TrialOptions& o) { return trials_->Run(o); }
  // A small trial: 40 candidates (about half reachable here), at most 12 SQP steps per target.
  static TrialOptions Small(int threads) {
    TrialOptions o;
    o.scene = 10;
    o.object = "035_power_drill";
    o.method = "multi";
    o.seed = 2;
    o.grasps = 40;
    o.sqp.max_steps = 12;
    o.threads = threads;
    return o;
  }
  static World* world_;
  static testing::SharedGraspTrials* trials_;
};
World* MultiGoalTest::world_ = nullptr;
testing::SharedGraspTrials* MultiGoalTest::trials_ = nullptr;

// One restart per target after the first, at the iteration where the next target's steps begin, and every
// target attempted exactly once (a run without path repair, whose steps continue on the best target).
void ExpectOneRunPerTarget(const TrialResult& r) {
  ASSERT_FALSE(r.history.empty());
  std::set<int> seen{r.history.front().target};
  size_t s = 0;
  for (size_t i = 1; i < r.history.size(); ++i) {
    if (r.history[i].target == r.history[i - 1].target) continue;
    ASSERT_LT(s, r.switches.size()) << "a target change without a restart at row " << i;
    EXPECT_EQ(r.switches[s].iteration, r.history[i].iteration - 1) << "restart " << s;
    EXPECT_EQ(r.switches[s].from, r.history[i - 1].target);
    EXPECT_EQ(r.switches[s].to, r.history[i].target);
    EXPECT_EQ(r.switches[s].kind, "restart");
    EXPECT_TRUE(seen.insert(r.history[i].target).second) << "target " << r.history[i].target << " twice";
    ++s;
  }
  EXPECT_EQ(s, r.switches.size());
  for (size_t i = 0; i < r.history.size(); ++i) EXPECT_EQ(r.history[i].iteration, static_cast<int>(i) + 1);
}

TEST_F(MultiGoalTest, ConcurrentTargetsGiveTheSequentialRun) {
  const TrialResult one = Run(Small(1));
  const TrialResult two = Run(Small(2));
  EXPECT_EQ(one.termination.rfind("all_targets_tried", 0), 0u) << one.termination;
  ASSERT_GE(one.switches.size(), 3u) << "the test needs several targets";

  EXPECT_EQ(two.termination, one.termination);
  EXPECT_EQ(two.best_merit, one.best_merit);
  EXPECT_EQ(two.final_target, one.final_target);
  EXPECT_EQ(two.trajectory, one.trajectory);
  EXPECT_EQ(two.success, one.success);
  EXPECT_EQ(two.initial_target, one.initial_target);
  EXPECT_EQ(two.reachable_checked, one.reachable_checked);
  EXPECT_EQ(two.iterations, one.iterations);
  ASSERT_EQ(two.history.size(), one.history.size());
  for (size_t i = 0; i < one.history.size(); ++i) {
    EXPECT_EQ(two.history[i].iteration, one.history[i].iteration) << i;
    EXPECT_EQ(two.history[i].target, one.history[i].target) << i;
    EXPECT_EQ(two.history[i].merit, one.history[i].merit) << i;
    EXPECT_EQ(two.history[i].violation, one.history[i].violation) << i;
  }
  ASSERT_EQ(two.switches.size(), one.switches.size());
  for (size_t i = 0; i < one.switches.size(); ++i) {
    EXPECT_EQ(two.switches[i].iteration, one.switches[i].iteration) << i;
    EXPECT_EQ(two.switches[i].from, one.switches[i].from) << i;
    EXPECT_EQ(two.switches[i].to, one.switches[i].to) << i;
  }
  // The solve summary counts every worker's steps, and names the same last solve.
  EXPECT_EQ(two.solve.termination, one.solve.termination);
  EXPECT_EQ(two.solve.message, one.solve.message);
  const SqpStatistics &a = one.solve.statistics, &b = two.solve.statistics;
  EXPECT_EQ(b.steps, a.steps);
  EXPECT_EQ(b.accepted_steps, a.accepted_steps);
  EXPECT_EQ(b.rejected_steps, a.rejected_steps);
  EXPECT_EQ(b.subproblem_solves, a.subproblem_solves);
  EXPECT_EQ(b.subproblem_failures, a.subproblem_failures);
  EXPECT_EQ(b.penalty_increases, a.penalty_increases);
  if (one.termination.find("+repair") == std::string::npos) {
    EXPECT_EQ(a.steps, one.iterations);
  }
}

// The best is the first state of the seeded order with the lowest merit, and time_to_best is when that
// state was computed: no later than the end, and the wall time of its step (or of its target's start).
// The sanitizer pass runs it with two threads only (one thread's run is ConcurrentTargetsGiveTheSequentialRun's).
TEST_F(MultiGoalTest, OneRunPerTargetAndTheBestIsTheLowestStateAtItsTime) {
  for (int threads = testing::Repetitions(1, 2); threads <= 2; ++threads) {
    TrialOptions o = Small(threads);
    o.repair_rounds = 0;  // a repair re-judges the best on the repaired problem
    const TrialResult r = Run(o);
    ExpectOneRunPerTarget(r);
    const IterationRecord* lowest = &r.history.front();
    for (const IterationRecord& h : r.history)
      if (h.merit < lowest->merit) lowest = &h;
    EXPECT_LE(r.best_merit, lowest->merit) << threads;
    EXPECT_GT(r.time_to_best_ms, 0.0);
    EXPECT_LE(r.time_to_best_ms, r.time_to_finish_ms) << threads;
    if (r.best_merit == lowest->merit) {
      EXPECT_EQ(r.final_target, lowest->target) << threads;
      EXPECT_NEAR(r.time_to_best_ms, lowest->wall_ms, 1.0) << threads;  // the step's clock reading, then the best's
    }
  }
}

// Both arms, two threads: Multi-Goal runs its arms in turn, each on both threads (Strategy::
// SpreadsOverThreads), so a ranked second arm that is not needed never starts, and the answer is the
// one-thread trial's.
TEST_F(MultiGoalTest, BothArmsRunInTurnOnAllThreads) {
  const TrialWorlds worlds(10, "both", ProblemOptions{}.query_distance_m);
  TrialOptions o = Small(1);
  o.arm = "both";
  o.arm_enough_merit = o.success_merit;  // any success is enough
  const TrialResult one = RunArmTrial(worlds, o, trials_->grasps());
  o.threads = 2;
  const TrialResult two = RunArmTrial(worlds, o, trials_->grasps());
  ASSERT_TRUE(one.success) << "the test needs a first arm that is enough";
  ASSERT_EQ(two.arms.size(), 2u);
  EXPECT_EQ(two.arm, one.arm);
  EXPECT_EQ(two.best_merit, one.best_merit);
  EXPECT_EQ(two.trajectory, one.trajectory);
  EXPECT_EQ(two.iterations, one.iterations);
  for (const ArmSummary& a : two.arms) {
    if (a.rank == 0) {
      EXPECT_EQ(a.status, kArmPlanned);
    } else {
      EXPECT_EQ(a.status, kArmNotNeeded);
      EXPECT_EQ(a.time_to_finish_ms, 0.0) << "the second arm started beside the first";
    }
  }
}

}  // namespace
}  // namespace switchopt
