// Dual-arm trials (planner/trial/arm_trial.h, planner/trial/arm_schedule.h): the answer rule; the arm
// rule's schedule against hand-made arm runs of known durations and outcomes (sequential times add up,
// concurrent ones overlap, an arm ranked second is not run or is stopped once the first succeeded, an
// exception in one arm leaves the other's answer standing); the grasp set and the left arm's trial do
// not depend on whether the right arm plans beside it; a trial whose object only the left arm reaches.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "planner/trial/arm_trial.h"

namespace switchopt {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

TEST(ArmTrialTest, SuccessBeatsFailureThenLowerMeritWins) {
  TrialResult a, b;
  a.success = false, a.best_merit = 0.001;
  b.success = true, b.best_merit = 0.02;
  EXPECT_TRUE(BetterAnswer(b, a));
  EXPECT_FALSE(BetterAnswer(a, b));
  a.success = true;
  EXPECT_TRUE(BetterAnswer(a, b));
  EXPECT_FALSE(BetterAnswer(b, a));
}

TEST(ArmTrialTest, ArmOptions) {
  EXPECT_EQ(ArmsOf("both"), (std::vector<Arm>{Arm::kRight, Arm::kLeft}));
  EXPECT_EQ(ArmsOf("left"), std::vector<Arm>{Arm::kLeft});
  EXPECT_THROW(ArmsOf("middle"), std::invalid_argument);
  TrialOptions o;
  o.arm = "middle";
  EXPECT_NE(o.Validate().find("unknown arm"), std::string::npos);
  o.arm = "both";
  o.arm_rule = "fastest";
  EXPECT_NE(o.Validate().find("unknown arm rule"), std::string::npos);
}

// A hand-made arm run: takes `ms` of wall time (sleeping, so the machine's load does not stretch it),
// stopping within a millisecond once *stop is set, then returns `success` (or throws `throws`).
struct FakeArm {
  double ms = 0;
  bool success = true;
  double merit = 0.01;
  std::string throws = "";
};
FakeArm Throws(double ms, const std::string& what) { return {ms, true, 0.01, what}; }

struct FakeArms {
  std::vector<FakeArm> arms;
  std::vector<int> started = std::vector<int>(2, 0);
  TrialResult operator()(int k, const std::atomic<bool>* stop, int) {
    ++started[k];
    const auto start = Clock::now();
    while (MsSince(start) < arms[k].ms) {
      if (stop && stop->load()) throw TrialStopped();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (!arms[k].throws.empty()) throw std::runtime_error(arms[k].throws);
    TrialResult r;
    r.success = arms[k].success;
    r.best_merit = arms[k].merit;
    r.time_to_finish_ms = arms[k].ms;
    r.time_to_best_ms = arms[k].ms / 2;
    return r;
  }
};

std::vector<ArmOutcome> Schedule(FakeArms& fake, const std::string& rule, int threads, double enough_merit = 0.03) {
  WorkerPool pool(threads);
  return ScheduleArms(2, rule, enough_merit, threads, pool,
                      [&](int k, const std::atomic<bool>* stop, int t) { return fake(k, stop, t); });
}

// One thread: the second arm starts when the first has ended, and the answer (rule "all") is known only
// after both: 120 + 200 ms.
TEST(ArmScheduleTest, InTurnTheArmsTimesAddUp) {
  FakeArms fake{{{120, true, 0.02}, {200, true, 0.01}}};
  const std::vector<ArmOutcome> out = Schedule(fake, "all", 1);
  ASSERT_EQ(out[0].status, kArmPlanned);
  ASSERT_EQ(out[1].status, kArmPlanned);
  EXPECT_GE(out[1].start_ms, 120.0);
  EXPECT_GE(AnswerKnownMs(out), 320.0);
  EXPECT_LT(AnswerKnownMs(out), 320.0 + 100.0);
}

// Two threads: both arms start at once, so the answer is known after the slower one: 200 ms, not 320.
TEST(ArmScheduleTest, ConcurrentArmsOverlap) {
  FakeArms fake{{{120, true, 0.02}, {200, true, 0.01}}};
  const std::vector<ArmOutcome> out = Schedule(fake, "all", 2);
  ASSERT_EQ(out[1].status, kArmPlanned);
  EXPECT_LT(out[1].start_ms, 60.0);
  EXPECT_GE(AnswerKnownMs(out), 200.0);
  EXPECT_LT(AnswerKnownMs(out), 300.0);
}

// In turn (a method whose own work spreads over threads, Strategy::SpreadsOverThreads), two threads:
// each arm gets both threads, one after the other; under "ranked" a first arm that is enough means the
// second never starts.
TEST(ArmScheduleTest, InTurnEachArmGetsEveryThread) {
  FakeArms fake{{{120, true, 0.02}, {200, true, 0.01}}};
  WorkerPool pool(2);
  std::vector<int> threads_of(2, 0);
  const ArmRun run = [&](int k, const std::atomic<bool>* stop, int t) {
    threads_of[k] = t;
    return fake(k, stop, t);
  };
  std::vector<ArmOutcome> out = ScheduleArms(2, "all", 0.03, 2, pool, run, true);
  ASSERT_EQ(out[1].status, kArmPlanned);
  EXPECT_EQ(threads_of, (std::vector<int>{2, 2}));
  EXPECT_GE(out[1].start_ms, 120.0);
  EXPECT_GE(AnswerKnownMs(out), 320.0);
  out = ScheduleArms(2, "ranked", 0.03, 2, pool, run, true);
  EXPECT_EQ(fake.started[1], 1) << "the second arm did not start again";
  EXPECT_EQ(out[1].status, kArmNotNeeded);
  EXPECT_EQ(out[1].own_ms, 0.0);
}

// Rule "ranked", one thread: the first arm succeeded, so the second never starts; the answer is known
// when the first ends.
TEST(ArmScheduleTest, RankedSkipsTheSecondArmAfterASuccess) {
  FakeArms fake{{{80, true, 0.02}, {200, true, 0.001}}};
  const std::vector<ArmOutcome> out = Schedule(fake, "ranked", 1);
  EXPECT_EQ(fake.started[1], 0);
  EXPECT_EQ(out[1].status, kArmNotNeeded);
  EXPECT_EQ(out[1].own_ms, 0.0);
  EXPECT_GE(AnswerKnownMs(out), 80.0);
  EXPECT_LT(AnswerKnownMs(out), 180.0);
}

// Rule "ranked", two threads: the second arm (which would take 5 s) is stopped once the first succeeds.
TEST(ArmScheduleTest, RankedStopsTheConcurrentSecondArmAfterASuccess) {
  FakeArms fake{{{80, true, 0.02}, {5000, true, 0.001}}};
  const auto start = Clock::now();
  const std::vector<ArmOutcome> out = Schedule(fake, "ranked", 2);
  EXPECT_LT(MsSince(start), 2000.0);
  EXPECT_EQ(fake.started[1], 1);
  EXPECT_EQ(out[1].status, kArmNotNeeded);
  EXPECT_LT(out[1].own_ms, 2000.0);
  EXPECT_LT(AnswerKnownMs(out), 1000.0);
}

// Rule "ranked": after the first arm's failure the second runs to its end, in turn or beside it.
TEST(ArmScheduleTest, RankedRunsTheSecondArmAfterAFailure) {
  for (int threads : {1, 2}) {
    FakeArms fake{{{80, false, 0.5}, {150, true, 0.01}}};
    const std::vector<ArmOutcome> out = Schedule(fake, "ranked", threads);
    ASSERT_EQ(out[1].status, kArmPlanned) << threads;
    EXPECT_GE(AnswerKnownMs(out), threads == 1 ? 230.0 : 150.0) << threads;
    const TrialResult r = ArmTrialAnswer({Arm::kLeft, Arm::kRight}, out);
    EXPECT_TRUE(r.success);
    EXPECT_DOUBLE_EQ(r.best_merit, 0.01);
    // The second arm's time to best moves onto the trial's clock: after the first arm in turn.
    EXPECT_GE(r.time_to_best_ms, threads == 1 ? 80.0 + 75.0 : 75.0) << threads;
    ASSERT_EQ(r.arms.size(), 2u);
    EXPECT_EQ(r.arms[0].arm, "right");  // in the order right, left, with their ranks
    EXPECT_EQ(r.arms[0].rank, 1);
    EXPECT_EQ(r.arms[1].rank, 0);
    EXPECT_FALSE(r.arms[1].success);
    EXPECT_EQ(r.arms[1].status, kArmPlanned);
  }
}

// Rule "ranked": a success above the enough-merit bar is not enough, so the second arm runs and the lower
// merit is kept; at or below the bar the second arm is not needed.
TEST(ArmScheduleTest, RankedRunsTheSecondArmAfterASuccessAboveTheBar) {
  FakeArms fake{{{60, true, 0.02}, {60, true, 0.004}}};
  const std::vector<ArmOutcome> out = Schedule(fake, "ranked", 1, 0.01);
  ASSERT_EQ(out[1].status, kArmPlanned);
  EXPECT_DOUBLE_EQ(ArmTrialAnswer({Arm::kRight, Arm::kLeft}, out).best_merit, 0.004);
  FakeArms at_bar{{{60, true, 0.01}, {60, true, 0.004}}};
  EXPECT_EQ(Schedule(at_bar, "ranked", 1, 0.01)[1].status, kArmNotNeeded);
}

// An exception in one arm leaves the other arm's answer standing, and is recorded in its own entry;
// with no answer at all, the exception is what the trial throws.
TEST(ArmScheduleTest, AnExceptionInOneArmKeepsTheOthersAnswer) {
  for (const std::string rule : {"ranked", "all"}) {
    FakeArms fake{{Throws(30, "solver blew up"), {60, true, 0.02}}};
    const std::vector<ArmOutcome> out = Schedule(fake, rule, 2);
    EXPECT_EQ(out[0].status, kArmError) << rule;
    const TrialResult r = ArmTrialAnswer({Arm::kRight, Arm::kLeft}, out);
    EXPECT_TRUE(r.success) << rule;
    EXPECT_DOUBLE_EQ(r.best_merit, 0.02) << rule;
    EXPECT_EQ(r.arms[0].status, kArmError) << rule;
    EXPECT_EQ(r.arms[0].error, "solver blew up") << rule;
    EXPECT_EQ(r.arms[1].status, kArmPlanned) << rule;
  }
  FakeArms both_fail{{Throws(10, "first"), Throws(10, "second")}};
  const std::vector<ArmOutcome> out = Schedule(both_fail, "ranked", 1);
  EXPECT_THROW(ArmTrialAnswer({Arm::kRight, Arm::kLeft}, out), std::runtime_error);
}

// AnswerKnownMs on hand-made clocks: a planned arm ends at its strategy's end, any other when it returned;
// arms that were not needed do not count.
TEST(ArmScheduleTest, AnswerKnownWhenTheLastNeededArmEnds) {
  std::vector<ArmOutcome> out(2);
  out[0].status = kArmPlanned;
  out[0].result = TrialResult{};
  out[0].result->time_to_finish_ms = 300;
  out[0].own_ms = 310;  // the path check after the strategy's end
  out[1].status = kArmNoReachableGrasp;
  out[1].start_ms = 310;
  out[1].own_ms = 40;
  EXPECT_DOUBLE_EQ(AnswerKnownMs(out), 350.0);
  out[1].start_ms = 0;
  EXPECT_DOUBLE_EQ(AnswerKnownMs(out), 300.0);
  out[1].status = kArmNotNeeded;
  out[1].own_ms = 900;
  EXPECT_DOUBLE_EQ(AnswerKnownMs(out), 300.0);
}

// The grasp set is the same whichever arm's World generates it (bit for bit: the left arm's gripper
// capsules, computed through its own chain, differ from the right's by rounding).
TEST(ArmTrialTest, GraspSetDoesNotDependOnTheArm) {
  TrialOptions o;
  o.grasps = 60;
  const TrialWorlds worlds(10, "both", o.problem.query_distance_m);
  const GraspSet right = TrialGraspSet(worlds.Get(Arm::kRight), o);
  const GraspSet left = TrialGraspSet(worlds.Get(Arm::kLeft), o);
  ASSERT_EQ(right.grasps.size(), left.grasps.size());
  int differ = 0;
  for (size_t i = 0; i < right.grasps.size(); ++i) {
    const Pose& a = right.grasps[i].T_object_grasp;
    const Pose& b = left.grasps[i].T_object_grasp;
    differ += a.position != b.position || a.rotation.coeffs() != b.rotation.coeffs() ||
              right.grasps[i].opening_m != left.grasps[i].opening_m;
  }
  EXPECT_EQ(differ, 0) << "of " << right.grasps.size();
}

// `--arm left` alone plans exactly as the left arm inside `--arm both` (rule "all", both arms at once).
TEST(ArmTrialTest, LeftAloneReproducesTheLeftArmOfBoth) {
  TrialOptions o;
  o.scene = 10;
  o.object = "035_power_drill";
  o.method = "switchopt";
  o.grasps = 40;
  o.arm_rule = "all";
  o.threads = 2;
  const TrialWorlds worlds(10, "both", o.problem.query_distance_m);
  // One grasp set for both runs (it does not depend on the arm: GraspSetDoesNotDependOnTheArm).
  const GraspSet grasps = TrialGraspSet(worlds.Get(Arm::kRight), o);
  const TrialResult both = RunArmTrial(worlds, o, grasps);
  o.arm = "left";
  const TrialResult left = RunArmTrial(worlds, o, grasps);
  ASSERT_EQ(both.arms.size(), 2u);
  const ArmSummary& in_both = both.arms[1];
  ASSERT_EQ(in_both.arm, "left");
  ASSERT_EQ(in_both.status, kArmPlanned);
  EXPECT_EQ(in_both.best_merit, left.best_merit);  // bit for bit
  EXPECT_EQ(in_both.iterations, left.iterations);
  EXPECT_EQ(in_both.termination, left.termination);
  EXPECT_EQ(in_both.solve.statistics.steps, left.solve.statistics.steps);
  // (The work counters candidate_evaluations and ik_computed depend on the thread count, which differs:
  // one per arm inside "both", two alone; the answer does not.)
  if (both.arm == "left") {
    EXPECT_EQ(both.trajectory, left.trajectory);
  }
}

// Scene 10's sugar box lies on the robot's left (y = +0.26), out of the right arm's reach.
TEST(ArmTrialTest, ObjectOnTheLeftIsGraspedWithTheLeftArm) {
  TrialOptions o;
  o.scene = 10;
  o.object = "004_sugar_box";
  o.method = "single";
  o.grasps = 60;
  o.threads = 2;  // both arms at once
  o.arm_rule = "all";
  const TrialWorlds worlds(10, "both", o.problem.query_distance_m);
  const GraspSet grasps = TrialGraspSet(worlds.Get(Arm::kRight), o);  // for both arms, generated once
  const TrialResult r = RunArmTrial(worlds, o, grasps);
  EXPECT_EQ(r.arm, "left");
  ASSERT_EQ(r.arms.size(), 2u);
  EXPECT_EQ(r.arms[0].arm, "right");
  EXPECT_EQ(r.arms[0].status, kArmNoReachableGrasp);
  EXPECT_NE(r.arms[0].error.find("no reachable grasp"), std::string::npos) << r.arms[0].error;
  EXPECT_EQ(r.arms[1].arm, "left");
  EXPECT_EQ(r.arms[1].status, kArmPlanned);
  EXPECT_EQ(r.arms[1].rank, 0);  // the nearer shoulder
  EXPECT_TRUE(r.arms[1].error.empty()) << r.arms[1].error;
  EXPECT_EQ(r.arms[1].success, r.success);
  EXPECT_DOUBLE_EQ(r.arms[1].best_merit, r.best_merit);
  // Rule "ranked" plans the left arm first; after its success (any, here) the right arm is not needed.
  o.arm_rule = "ranked";
  o.arm_enough_merit = o.success_merit;
  const TrialResult ranked = RunArmTrial(worlds, o, grasps);
  ASSERT_TRUE(ranked.success);
  EXPECT_EQ(ranked.arms[0].status, kArmNotNeeded);
  EXPECT_EQ(ranked.best_merit, r.best_merit);
  // Planning with the right arm alone has no answer at all.
  o.arm = "right";
  EXPECT_THROW(RunArmTrial(worlds, o), NoReachableGrasp);
}

}  // namespace
}  // namespace switchopt
