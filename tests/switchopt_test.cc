// SwitchOpt's rules (paper §II-B) against hand-computed values, tail reconstruction, and whole trials:
// determinism, exploration and the no-exploration ablation, the final refinement's restart from the best
// target, the identical initial target across methods, the solve summary. (Algorithm 1's decisions on a
// scripted solver: switchopt_loop_test.)
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "planner/strategy/switchopt_rules.h"
#include "planner/trial/trial.h"
#include "planner/trial_data/trial_result_json.h"
#include "planner/trajopt/trajectory.h"
#include "tests/sanitizer_pass.h"
#include "tests/shared_grasp_trials.h"
#include "tests/test_scene.h"

namespace switchopt {
namespace {

TEST(ShrinkingTail, MatchesEquation9ByHand) {
  // N = 30, N_it = 200, s_min = 6: s_t = max(6, floor(30 - t/200 * 24)).
  EXPECT_EQ(ShrinkingTail(0, 30, 200, 6), 30);
  EXPECT_EQ(ShrinkingTail(1, 30, 200, 6), 29);    // floor(29.88)
  EXPECT_EQ(ShrinkingTail(100, 30, 200, 6), 18);  // floor(18)
  EXPECT_EQ(ShrinkingTail(199, 30, 200, 6), 6);   // floor(6.12)
  EXPECT_EQ(ShrinkingTail(200, 30, 200, 6), 6);
  EXPECT_EQ(ShrinkingTail(500, 30, 200, 6), 6);   // never below s_min
  EXPECT_EQ(ShrinkingTail(5, 30, 0, 6), 6);       // max(1, N_it) guards N_it = 0
}

TEST(HorizonFromTail, ClampsToTheRange) {
  SwitchOptOptions o;
  EXPECT_EQ(HorizonFromTail(3, o), 6);
  EXPECT_EQ(HorizonFromTail(17, o), 17);
  EXPECT_EQ(HorizonFromTail(45, o), 30);
}

TEST(LogMeritSlope, FitsAnExponentialExactly) {
  std::vector<double> m;
  for (int k = 0; k < 20; ++k) m.push_back(2.0 * std::exp(-0.3 * k));
  EXPECT_NEAR(LogMeritSlope(m, 12), -0.3, 1e-12);
  // By hand: log merits 0, log 2, log 4 at x = 0, 1, 2 -> slope log 2.
  EXPECT_NEAR(LogMeritSlope({1.0, 2.0, 4.0}, 12), std::log(2.0), 1e-12);
  // Only the last `window` values count.
  EXPECT_NEAR(LogMeritSlope({100.0, 1.0, 1.0, 1.0}, 3), 0.0, 1e-12);
  EXPECT_EQ(LogMeritSlope({5.0}, 12), 0.0);
}

TEST(PredictMerit, IsEquation8) { EXPECT_NEAR(PredictMerit(0.2, -0.1, 10), 0.2 * std::exp(-1.0), 1e-15); }

TEST(Hysteresis, JustUnderTheThresholdDoesNotSwitchJustOverDoes) {
  SwitchOptOptions o;  // tau_abs 1e-3, tau_rel 8e-3
  const double m_stay = 1.0;  // threshold = max(1e-3, 8e-3) = 8e-3
  EXPECT_DOUBLE_EQ(SwitchThreshold(m_stay, o), 8e-3);
  EXPECT_FALSE(DecisionSwitch(m_stay - 8e-3 + 1e-9, m_stay, o));  // improvement just below the threshold
  EXPECT_TRUE(DecisionSwitch(m_stay - 8e-3 - 1e-9, m_stay, o));   // just above it
  EXPECT_DOUBLE_EQ(SwitchThreshold(0.01, o), 1e-3);               // small merits: the absolute floor
}

TEST(RebuildTail, KeepsTheHeadBitForBitAndEndsAtTheCandidateIk) {
  ProblemOptions p;
  Trajectory head(p.num_waypoints);
  for (int i = 0; i < p.num_waypoints; ++i) head[i] = JointVector::Constant(0.01 * i + 0.123456789);
  JointVector q_standoff = JointVector::Constant(0.5), q_grasp = JointVector::Constant(0.7);
  q_standoff.tail<2>().setZero();
  q_grasp.tail<2>().setConstant(0.02);
  const int first_free = 12;
  const Trajectory x = RebuildTail(p, head, first_free, q_standoff, q_grasp, 0.04);
  for (int i = 0; i < first_free; ++i) EXPECT_EQ(x[i], head[i]) << i;  // bit for bit
  EXPECT_EQ(x[p.standoff_waypoint()], q_standoff);
  EXPECT_EQ(x.back(), q_grasp);
  // Full-seed reconstruction reuses nothing but the start.
  const Trajectory full = RebuildTail(p, head, 1, q_standoff, q_grasp, 0.04);
  EXPECT_EQ(full.front(), head.front());
  for (int i = 1; i < p.standoff_waypoint(); ++i) {
    const double s = static_cast<double>(i) / p.standoff_waypoint();
    JointVector expected = head[0] + s * (q_standoff - head[0]);
    expected.tail<2>().setZero();  // fingers closed before the standoff
    EXPECT_LT((full[i] - expected).norm(), 1e-12) << i;
  }
}

class TrialTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = World::Load(10).release();
    world_->SetQueryDistance(ProblemOptions{}.query_distance_m);
    trials_ = new testing::SharedGraspTrials(*world_, Small("single", 0));
  }
  static void TearDownTestSuite() {
    delete trials_;
    delete world_;
  }
  // The suite's trials share one grasp set (tests/shared_grasp_trials.h; ~20 generations of the same set
  // before); StartIsExactAndLimitsHold still goes through RunTrial.
  static TrialResult Run(const TrialOptions& o) { return trials_->Run(o); }
  static TrialOptions Small(const std::string& method, uint64_t seed) {
    TrialOptions o;
    o.scene = 10;
    o.object = "035_power_drill";
    o.method = method;
    o.seed = seed;
    o.grasps = 60;
    // Half the loop budget in the sanitizer pass: the same rules and decision points, fewer steps between.
    o.switchopt.n_it = testing::Repetitions(40, 20);
    o.sqp.max_steps = 60;
    o.threads = 2;
    return o;
  }
  static World* world_;
  static testing::SharedGraspTrials* trials_;
};
World* TrialTest::world_ = nullptr;
testing::SharedGraspTrials* TrialTest::trials_ = nullptr;

// Algorithm 1 considers a switch at t = 1 (no cooldown yet), and with epsilon_explore = 1 its exploration
// draw always accepts the best alternative: such a run switches at its first iteration whatever the seed
// (given a second reachable candidate), so the tests below need no seeds found by running the program.
TrialOptions AlwaysExplore(TrialOptions o) {
  o.switchopt.epsilon_explore = 1.0;
  o.switchopt.stop_when_settled = false;
  return o;
}

TEST_F(TrialTest, SameSeedSameResult) {
  const TrialResult a = Run(AlwaysExplore(Small("switchopt", 3)));
  const TrialResult b = Run(AlwaysExplore(Small("switchopt", 3)));
  ASSERT_FALSE(a.switches.empty()) << "epsilon 1 switches at t = 1";
  EXPECT_EQ(a.switches.front().iteration, 1);
  EXPECT_EQ(a.best_merit, b.best_merit);
  EXPECT_EQ(a.iterations, b.iterations);
  ASSERT_EQ(a.switches.size(), b.switches.size());
  for (size_t i = 0; i < a.switches.size(); ++i) EXPECT_EQ(a.switches[i].to, b.switches[i].to);
  EXPECT_EQ(a.trajectory, b.trajectory);
}

TEST_F(TrialTest, EveryMethodStartsFromTheSameTarget) {
  // The initial target is chosen before the first step: a one-step run of each method shows it.
  auto initial_target = [](const char* method) {
    TrialOptions o = Small(method, 5);
    o.switchopt.n_it = 1;
    o.sqp.max_steps = 1;
    o.switchopt.refine_max_steps = 1;
    o.repair_rounds = 0;
    return Run(o).initial_target;
  };
  const int initial = initial_target("single");
  for (const char* m : {"switchopt", "switchopt-noexplore", "switchopt-fullseed"})
    EXPECT_EQ(initial_target(m), initial) << m;
  EXPECT_EQ(Run(Small("switchopt", 5)).initial_target, initial) << "the full run's start";
}

// With epsilon_explore = 1 the full method switches at t = 1; the ablation ignores epsilon (it never
// explores), so every switch it makes is a decision. Both are the same run up to t = 1's draw (same seed,
// same steps, the draw is made either way), so the ablation switches at t = 1 exactly when the full
// method's switch there was a decision rather than an exploration. The sanitizer pass runs the first seed
// only (the same two trials' code, tests/sanitizer_pass.h).
TEST_F(TrialTest, FullMethodExploresAndTheAblationOnlyDecides) {
  constexpr uint64_t kSeeds[] = {1, 4};
  for (int k = 0; k < testing::Repetitions(2, 1); ++k) {
    const uint64_t seed = kSeeds[k];
    const TrialResult full = Run(AlwaysExplore(Small("switchopt", seed)));
    ASSERT_FALSE(full.switches.empty()) << "seed " << seed;
    EXPECT_EQ(full.switches.front().iteration, 1) << "seed " << seed;
    const TrialResult ablation = Run(AlwaysExplore(Small("switchopt-noexplore", seed)));
    for (const SwitchRecord& s : ablation.switches) EXPECT_EQ(s.kind, "decision") << "seed " << seed;
    const bool ablation_switched_at_1 = !ablation.switches.empty() && ablation.switches.front().iteration == 1;
    EXPECT_EQ(ablation_switched_at_1, full.switches.front().kind == "decision") << "seed " << seed;
    if (ablation_switched_at_1) {
      EXPECT_EQ(ablation.switches.front().to, full.switches.front().to) << "seed " << seed;
    }
  }
}

// Algorithm 1 line 21: after N_it iterations the SQP continues from the best snapshot of the whole run, on
// its target, not from where the loop ended. Checked as an invariant on every budget-terminated run of a
// few seeds (every post-budget iteration, i.e. refinement and path repair, and final_target are on the
// loop's best target), not on the first seed whose loop ends away from its best: which seeds do that moves
// with the SQP's rounding (the direct chain kinematics of f7c06b4 left none in seeds 0..31), so requiring
// one here made a correct change fail. The away-from-best case itself is pinned deterministically by
// switchopt_loop_test's RefinesTheBestTargetNotTheCurrentOne (seeds 6 and 7 explore at every decision point,
// so they switch twice; before f7c06b4 three of these runs ended away from their best, with it none).
// The loop's best is read from the history's step merits: a start's own merit is not a history row, so a
// run whose best state is a rebuilt start would be misread here; TrialSteps::RefineBest
// itself throws if the loop's best target and the recorder's best snapshot ever disagree.
//
// The sanitizer build runs three of the eight seeds (one of each kind: no exploration, exploration, always
// exploring): each seed runs the same code, where memory errors would show, at ~20x the Release time, and
// this test was the largest share of that pass.
#ifdef SWITCHOPT_SANITIZER_BUILD
constexpr uint64_t kRefinementSeeds[] = {0, 1, 6};
#else
constexpr uint64_t kRefinementSeeds[] = {0, 1, 2, 3, 4, 5, 6, 7};
#endif

TEST_F(TrialTest, FinalRefinementRestartsFromTheBestTarget) {
  int checked = 0, away = 0;
  for (uint64_t seed : kRefinementSeeds) {
    TrialOptions o = Small(seed % 2 ? "switchopt" : "switchopt-noexplore", seed);
    if (seed >= 6) o = AlwaysExplore(Small("switchopt", seed));
    const TrialResult r = Run(o);
    if (r.termination.rfind("budget", 0) != 0 || static_cast<int>(r.history.size()) <= o.switchopt.n_it) continue;
    const IterationRecord* best = &r.history.front();
    for (int i = 0; i < o.switchopt.n_it; ++i)
      if (r.history[i].merit < best->merit) best = &r.history[i];
    ++checked;
    std::cout << "[ note ] seed " << seed << " ended at the budget\n";
    if (r.history[o.switchopt.n_it - 1].target != best->target) ++away;
    for (size_t i = o.switchopt.n_it; i < r.history.size(); ++i)
      EXPECT_EQ(r.history[i].target, best->target) << "seed " << seed << " iteration " << r.history[i].iteration;
    EXPECT_EQ(r.final_target, best->target) << "seed " << seed;
  }
  ASSERT_GT(checked, 0) << "no run of the seeds ended at the budget with a refinement";
  std::cout << "[ note ] " << checked << " budget runs checked, " << away << " ended their loop away from the best target\n";
}

// The solve summary accounts for every SQP step of a trial and survives result.json.
TEST_F(TrialTest, SolveSummaryCountsTheTrialsSqpWorkAndRoundTrips) {
  // Its termination is the SQP's own when no path repair ran (a repair solves again): repairs are off
  // here (which seeds need one depends on the scene, the gripper data and the problem, not on the summary;
  // since the fingers may open ahead of their schedule, seeds 0-15 of this one all did).
  TrialOptions no_repair = Small("single", 0);
  no_repair.repair_rounds = 0;
  const TrialResult single = Run(no_repair);
  const SqpStatistics& c = single.solve.statistics;
  // Single-Goal steps until stagnation or convergence (then repairs): every step linearizes.
  EXPECT_EQ(c.steps, single.iterations);
  EXPECT_GT(c.accepted_steps, 0);
  EXPECT_LE(c.accepted_steps, c.steps);
  EXPECT_GE(c.subproblem_solves, c.accepted_steps + c.rejected_steps);
  EXPECT_GE(c.subproblem_solves, c.steps);
  ASSERT_EQ(single.termination.find("+repair"), std::string::npos) << "every seed needed a repair: " << single.termination;
  EXPECT_EQ(single.solve.termination, single.termination);
  EXPECT_FALSE(single.solve.message.empty());
  // Every step linearizes, solves a subproblem and evaluates; the SQP's time is part of the trial's.
  EXPECT_GT(c.linearize_ms, 0.0);
  EXPECT_GT(c.subproblem_ms, 0.0);
  EXPECT_GT(c.evaluate_ms, 0.0);
  // Single-Goal's trial is mostly its SQP (IK of the first target and the path check are the rest: 96 %
  // SQP in a 0.9 s run here), so a timer in the wrong unit or one that misses a phase fails one side.
  const double sqp_ms = c.linearize_ms + c.subproblem_ms + c.evaluate_ms;
  EXPECT_LE(sqp_ms, single.time_to_finish_ms);
  EXPECT_GE(sqp_ms, 0.5 * single.time_to_finish_ms);
  // SwitchOpt keeps stepping a converged SQP until its next decision: fewer linearized steps than iterations.
  const TrialResult sw = Run(Small("switchopt", 3));
  EXPECT_LE(sw.solve.statistics.steps, sw.iterations);
  EXPECT_GT(sw.solve.statistics.steps, 0);

  const TrialResult back = TrialResultFromJson(ToJson(sw, false));
  EXPECT_EQ(back.solve.termination, sw.solve.termination);
  EXPECT_EQ(back.solve.message, sw.solve.message);
  EXPECT_EQ(back.solve.statistics.steps, sw.solve.statistics.steps);
  EXPECT_EQ(back.solve.statistics.accepted_steps, sw.solve.statistics.accepted_steps);
  EXPECT_EQ(back.solve.statistics.rejected_steps, sw.solve.statistics.rejected_steps);
  EXPECT_EQ(back.solve.statistics.subproblem_solves, sw.solve.statistics.subproblem_solves);
  EXPECT_EQ(back.solve.statistics.subproblem_failures, sw.solve.statistics.subproblem_failures);
  EXPECT_EQ(back.solve.statistics.penalty_increases, sw.solve.statistics.penalty_increases);
  EXPECT_EQ(back.solve.statistics.subproblem_ms, sw.solve.statistics.subproblem_ms);
  // An older result without the summary reads with zeros; a malformed one names the field.
  nlohmann::json j = ToJson(sw, false);
  j.erase("solve");
  EXPECT_EQ(TrialResultFromJson(j).solve.statistics.steps, 0);
  j["solve"] = ToJson(sw, false)["solve"];
  j["solve"]["rejected_steps"] = "many";
  try {
    TrialResultFromJson(j);
    FAIL() << "a string step count was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rejected_steps"), std::string::npos) << e.what();
  }
}

// SwitchOptOptions::stop_when_settled: a run whose target converged to a successful merit, with no
// decision switch possible, leaves its loop before N_it (fewer iterations than the same seed without the
// rule: the total includes the refinement and path repair after the loop); without the rule, or when the
// merit cannot count as a success, the run uses the whole budget.
// Not every seed settles (a run may still need path repair at the budget): the first of a few that does
// is the subject, and at least one must.
TEST_F(TrialTest, SettledRunEndsBeforeTheBudget) {
  TrialOptions o;
  TrialResult settled;
  for (uint64_t seed = 0; seed < 5; ++seed) {
    o = Small("switchopt-noexplore", seed);
    o.switchopt.n_it = 200;
    settled = Run(o);
    if (settled.success && settled.termination.rfind("settled", 0) == 0) break;
  }
  ASSERT_TRUE(settled.success) << settled.termination;
  EXPECT_EQ(settled.termination.rfind("settled", 0), 0u) << settled.termination;
  o.switchopt.stop_when_settled = false;
  const TrialResult budget = Run(o);
  EXPECT_EQ(budget.termination.rfind("budget", 0), 0u) << budget.termination;
  EXPECT_GT(budget.iterations, o.switchopt.n_it);
  // Both runs refine and repair after their loops; the settled one left its loop early.
  EXPECT_LT(settled.iterations, budget.iterations) << "seed " << o.seed;
  o.switchopt.stop_when_settled = true;
  o.success_merit = 1e-9;  // no merit counts as a success: nothing settles
  EXPECT_EQ(Run(o).termination.rfind("budget", 0), 0u);
}

// Also the suite's shared grasp set's check: RunTrial (its own generation) and Run give the same trial.
TEST_F(TrialTest, StartIsExactAndLimitsHold) {
  const TrialResult r = RunTrial(*world_, Small("single", 0));
  const TrialResult shared = Run(Small("single", 0));
  EXPECT_EQ(shared.trajectory, r.trajectory);
  EXPECT_EQ(shared.best_merit, r.best_merit);
  EXPECT_EQ(shared.final_target, r.final_target);
  ASSERT_FALSE(r.trajectory.empty());
  EXPECT_EQ(r.trajectory.front(), StartConfiguration(RightArm()));
  for (const JointVector& q : r.trajectory) {
    EXPECT_TRUE((q.array() >= world_->lower_limits().array()).all());
    EXPECT_TRUE((q.array() <= world_->upper_limits().array()).all());
  }
}

TEST_F(TrialTest, UnknownObjectIsAnInvalidArgument) {
  TrialOptions o = Small("single", 0);
  o.object = "999_unicorn";
  EXPECT_THROW(RunTrial(*world_, o), std::invalid_argument);
  o = Small("bogus-method", 0);
  EXPECT_THROW(RunTrial(*world_, o), std::invalid_argument);
}

TEST(WaypointBounds, FingersMayOpenAheadOfTheirScheduleOnlyWhileOpening) {
  const ProblemOptions o;
  const std::unique_ptr<World> world = World::Load(10);
  const double opening = 0.04, tol = o.finger_tolerance_m;
  JointVector lo, hi;
  const int sw = o.standoff_waypoint();
  WaypointBounds(o, world->lower_limits(), world->upper_limits(), opening, sw, &lo, &hi);
  EXPECT_NEAR(hi[kFingerIndex0], tol, 1e-12) << "closed at the standoff";
  WaypointBounds(o, world->lower_limits(), world->upper_limits(), opening, sw + 1, &lo, &hi);
  EXPECT_NEAR(lo[kFingerIndex0], FingerSchedule(o, opening, sw + 1) - tol, 1e-12);
  EXPECT_NEAR(hi[kFingerIndex0], 0.5 * opening + tol, 1e-12) << "opening: up to the grasp's opening";
  WaypointBounds(o, world->lower_limits(), world->upper_limits(), opening, o.num_waypoints - 1, &lo, &hi);
  EXPECT_NEAR(lo[kFingerIndex0], 0.5 * opening - tol, 1e-12);
  EXPECT_NEAR(hi[kFingerIndex0], 0.5 * opening + tol, 1e-12);
  WaypointBounds(o, world->lower_limits(), world->upper_limits(), opening, 3, &lo, &hi);
  EXPECT_NEAR(hi[kFingerIndex0], tol, 1e-12) << "closed in the transit";
}

// Scene 130's gelatin box with the default problem: the fingers, ~0.1 m long, straddle
// the box from early in the approach, while they are still opening. With the fingers held on their
// schedule there (WaypointBounds without the opening allowance) this trial's path crossed the box in the
// middle of the second approach segment and failed (best merit 0.021, not collision free).
TEST(FingerScheduleTrialTest, FingersOpenBeforeTheyStraddleAFlatBox) {
  World world(LoadRobotDescription(DefaultUrdfPath()), ScenePath(130), Arm::kRight);
  world.SetQueryDistance(ProblemOptions{}.query_distance_m);
  TrialOptions o;
  o.scene = 130;
  o.object = "009_gelatin_box";
  o.method = "switchopt";
  o.seed = 0;
  o.threads = 1;
  const TrialResult r = RunTrial(world, o);
  EXPECT_TRUE(r.collision_free) << r.first_collision;
  EXPECT_TRUE(r.success) << "best merit " << r.best_merit;
}

TEST(TrialWithoutGraspTest, ObjectWithoutHoldableGraspNamesTheGeometricReason) {
  // A 0.2 m cube: every closing width exceeds the 0.09 m opening.
  const World world(LoadRobotDescription(DefaultUrdfPath()),
                    testing::WriteTestScene("cube", "<body name=\"cube\" pos=\"0.6 0 0.85\"><freejoint/>"
                                                    "<geom name=\"cube/box\" type=\"box\" size=\"0.1 0.1 0.1\"/></body>"));
  TrialOptions o;
  o.scene = 0;
  o.object = "cube";
  o.method = "single";
  try {
    RunTrial(world, o);
    FAIL() << "a trial without a holdable grasp ran";
  } catch (const NoReachableGrasp& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the 0.090 m opening"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace switchopt
