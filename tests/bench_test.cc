// `switchopt bench` / `switchopt report`: the Table I aggregation on hand-made results, the results file's
// tolerance of a torn last line, and the CLI end to end on a deliberately small benchmark (few grasps,
// short optimizations) so that it runs in seconds.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "planner/trial_data/trial_options.h"
#include "planner/trial_data/trial_result_json.h"
#include "tools/cli/bench_report.h"
#include "tools/cli/bench_trials.h"
#include "tools/cli/results_file.h"
#include "tools/cli/time_split.h"

#ifndef SWITCHOPT_BINARY
#error "SWITCHOPT_BINARY must be defined (path of the switchopt executable)"
#endif

namespace switchopt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A fresh directory per test process (ctest runs each test in its own process), removed when the test
// passed and kept for a look when it failed.
class TempDir {
 public:
  explicit TempDir(const std::string& name) : dir_("/tmp/switchopt_bench_test_" + std::to_string(getpid()) + "_" + name) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~TempDir() {
    if (!::testing::Test::HasFailure()) fs::remove_all(dir_);
  }
  operator std::string() const { return dir_; }

 private:
  std::string dir_;
};

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

struct RunResult {
  int code = -1;
  std::string out, err;
};

RunResult RunShell(const std::string& command, const std::string& dir) {
  const std::string out = dir + "/cli_stdout.txt", err = dir + "/cli_stderr.txt";
  const int status = std::system((command + " > " + out + " 2> " + err).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadText(out), ReadText(err)};
}

RunResult RunCli(const std::string& args, const std::string& dir) { return RunShell(std::string(SWITCHOPT_BINARY) + " " + args, dir); }

// A results line as the bench writes it, with the metrics given.
json Line(int scene, const std::string& object, const std::string& method, long seed, double merit, double best_ms,
          double finish_ms, bool success, bool no_grasp = false) {
  TrialResult r;
  r.scene = scene;
  r.object = object;
  r.method = method;
  r.seed = seed;
  r.best_merit = r.final_merit = merit;
  r.time_to_best_ms = best_ms;
  r.time_to_finish_ms = finish_ms;
  r.success = success;
  r.collision_free = success;
  r.initial_target = 7;
  if (no_grasp) r.error = "no reachable grasp candidate";
  json j = ToJson(r, true);
  j["key"] = BenchTrial{std::to_string(scene), object, method, static_cast<uint64_t>(seed)}.Key();
  j["tuning"] = "";
  return j;
}

void WriteLines(const std::string& path, const std::vector<json>& lines) {
  std::ofstream out(path);
  for (const json& j : lines) out << j.dump() << "\n";
}

const MethodRow& FindRow(const std::vector<MethodRow>& rows, const std::string& group, const std::string& method) {
  const auto it = std::find_if(rows.begin(), rows.end(), [&](const MethodRow& r) { return r.group == group && r.method == method; });
  if (it == rows.end()) throw std::runtime_error("no row " + group + " " + method);
  return *it;
}

// Hand-made results: switchopt on two objects of scene 10 (one trial without a reachable grasp) and
// single on one object of scene 25.
std::vector<json> HandMadeLines() {
  return {Line(10, "035_power_drill", "switchopt", 0, 0.01, 100, 1000, true),
          Line(10, "035_power_drill", "switchopt", 1, 0.02, 300, 3000, true),
          Line(10, "005_tomato_soup_can", "switchopt", 0, 0.06, 200, 2000, false),
          Line(10, "005_tomato_soup_can", "switchopt", 1, 0, 0, 0, false, /*no_grasp=*/true),
          Line(25, "004_sugar_box", "single", 0, 0.5, 50, 60, false)};
}

TEST(BenchReportTest, AggregatesLikeTableOneByHand) {
  const TempDir temp("aggregate");
  const std::string dir = temp;
  WriteLines(ResultsPath(dir), HandMadeLines());
  const ReportInput input = ReadReportInput(ResultsPath(dir));
  ASSERT_EQ(input.trials.size(), 5u);
  const std::vector<MethodRow> rows = Aggregate(input.trials);

  const MethodRow& all = FindRow(rows, "all", "switchopt");
  EXPECT_EQ(all.trials, 4);
  EXPECT_EQ(all.no_grasp, 1);
  // Over the three trials with a grasp: merits 0.01, 0.02, 0.06.
  EXPECT_NEAR(all.best_merit.mean, 0.03, 1e-12);
  EXPECT_NEAR(all.best_merit.std, std::sqrt((0.0004 + 0.0001 + 0.0009) / 2), 1e-12);
  EXPECT_NEAR(all.time_to_best_ms.mean, 200, 1e-9);
  EXPECT_NEAR(all.time_to_best_ms.std, 100, 1e-9);
  EXPECT_NEAR(all.time_to_finish_ms.mean, 2000, 1e-9);
  EXPECT_NEAR(all.time_to_finish_ms.median, 2000, 1e-9);
  EXPECT_NEAR(all.success_rate_planned, 2.0 / 3, 1e-12);
  EXPECT_NEAR(all.success_rate_all, 2.0 / 4, 1e-12);

  const MethodRow& drill = FindRow(rows, "scene:10/object:035_power_drill", "switchopt");
  EXPECT_EQ(drill.trials, 2);
  EXPECT_NEAR(drill.time_to_finish_ms.median, 2000, 1e-9);  // even count: mean of the middle two
  EXPECT_NEAR(drill.success_rate_planned, 1.0, 1e-12);
  const MethodRow& can = FindRow(rows, "scene:10/object:005_tomato_soup_can", "switchopt");
  EXPECT_EQ(can.no_grasp, 1);
  EXPECT_EQ(can.best_merit.std, 0);  // one trial with a grasp
  const MethodRow& single = FindRow(rows, "scene:25", "single");
  EXPECT_EQ(single.trials, 1);
  EXPECT_NEAR(single.success_rate_planned, 0.0, 1e-12);
  EXPECT_THROW(FindRow(rows, "scene:25", "switchopt"), std::runtime_error);

  // Table I order within a group: single before switchopt.
  EXPECT_EQ(rows[0].method, "single");
  EXPECT_EQ(rows[1].method, "switchopt");
  const std::string md = TableMarkdown(input, rows);
  EXPECT_NE(md.find("| SwitchOpt (ours) (`switchopt`) | 0.0300 ± 0.0265 | 200.0 ± 100.0 | 2000.0 ± 1000.0 | 2000.0 | 50.0% | 4 | 1 | 0 |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("### Scene 10, 035_power_drill"), std::string::npos);
  const std::string csv = TableCsv(rows);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + static_cast<long>(rows.size()));
  EXPECT_NE(csv.find("\nall,switchopt,4,1,0.03,"), std::string::npos) << csv;
}

// ---------------------------------------------------------------------------------------- benchmark.db

// Rows of an SQL query on the database at `path`, each column as text ("NULL" for NULL).
std::vector<std::vector<std::string>> Query(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  std::vector<std::vector<std::string>> rows;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    ADD_FAILURE() << "cannot open " << path;
    sqlite3_close(db);
    return rows;
  }
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db);
  while (stmt && sqlite3_step(stmt) == SQLITE_ROW) {
    rows.emplace_back();
    for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
      const unsigned char* text = sqlite3_column_text(stmt, c);
      rows.back().push_back(text ? reinterpret_cast<const char*>(text) : "NULL");
    }
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return rows;
}

// "name TYPE" of every column of `table`, and "pk:" + the primary key's columns in order.
std::vector<std::string> Columns(const std::string& db, const std::string& table) {
  std::vector<std::string> out;
  std::map<int, std::string> key;
  for (const auto& row : Query(db, "PRAGMA table_info(" + table + ")")) {  // cid, name, type, notnull, default, pk
    out.push_back(row[1] + " " + row[2] + (row[3] == "1" ? " NOT NULL" : ""));
    if (row[5] != "0") key[std::stoi(row[5])] = row[1];
  }
  std::string pk = "pk:";
  for (const auto& [i, name] : key) pk += " " + name;
  out.push_back(pk);
  return out;
}

// Successes per method of table.csv's "all" rows (success_rate_all x trials), read from the CSV text.
std::map<std::string, int> CsvSuccesses(const std::string& csv_path) {
  std::map<std::string, int> out;
  for (const std::string& line : Lines(csv_path)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (cells.size() > 15 && cells[0] == "all") out[cells[1]] = static_cast<int>(std::lround(std::stod(cells[15]) * std::stoi(cells[2])));
  }
  return out;
}

std::map<std::string, int> DbSolvedRuns(const std::string& db) {
  std::map<std::string, int> out;
  for (const auto& row : Query(db, "SELECT plannerConfigs.name, SUM(runs.solved) FROM runs JOIN plannerConfigs "
                                   "ON runs.plannerid = plannerConfigs.id GROUP BY plannerConfigs.name"))
    out[row[0]] = std::stoi(row[1]);
  return out;
}

// The schema of OMPL 1.5's ompl_benchmark_statistics.py (its CREATE TABLE statements, typed out here),
// the solved runs per planner against table.csv, and one run, its progress and one failed run read back.
TEST(BenchmarkDbTest, ReportWritesOmplsSchemaAndTheTrialsReadBack) {
  const TempDir temp("benchmark_db");
  const std::string dir = temp;
  std::vector<json> lines = HandMadeLines();
  // The second drill trial: a right-angle turn in joints 0 and 1 (a = b = 1, c = sqrt 2: OMPL's smoothness
  // adds k^2 = (2 (pi / 2) / 2)^2 = pi^2 / 4) and four SQP steps.
  JointVector q = JointVector::Zero();
  json trajectory = json::array();
  for (int i = 0; i < 3; ++i) {
    if (i == 1) q[0] = 1;
    if (i == 2) q[1] = 1;
    trajectory.push_back(std::vector<double>(q.data(), q.data() + kDof));
  }
  lines[1]["trajectory"] = trajectory;
  lines[1]["history"] = json::array({json::array({1, 10.0, 0.5, 0.4, 0.1, 3}), json::array({2, 20.0, 0.3, 0.2, 0.1, 3}),
                                     json::array({3, 30.0, 0.4, 0.3, 0.1, 3}), json::array({4, 40.0, 0.02, 0.02, 0.0, 3})});
  WriteLines(ResultsPath(dir), lines);
  const RunResult report = RunCli("report " + dir + " --no-plot --allow-incomplete", dir);
  ASSERT_EQ(report.code, 0) << report.err;
  const std::string db = dir + "/benchmark.db";
  EXPECT_TRUE(fs::exists(db)) << report.out;
  EXPECT_FALSE(fs::exists(db + ".tmp." + std::to_string(getpid()))) << "the temporary file is renamed";

  std::vector<std::string> tables;
  for (const auto& row : Query(db, "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name"))
    tables.push_back(row[0]);
  EXPECT_EQ(tables, (std::vector<std::string>{"enums", "experiments", "plannerConfigs", "progress", "runs"}));
  EXPECT_EQ(Columns(db, "experiments"),
            (std::vector<std::string>{"id INTEGER", "name VARCHAR(512)", "totaltime REAL", "timelimit REAL", "memorylimit REAL",
                                      "runcount INTEGER", "version VARCHAR(128)", "hostname VARCHAR(1024)", "cpuinfo TEXT",
                                      "date DATETIME", "seed VARCHAR(24)", "setup TEXT", "pk: id"}));
  EXPECT_EQ(Columns(db, "plannerConfigs"),
            (std::vector<std::string>{"id INTEGER", "name VARCHAR(512) NOT NULL", "settings TEXT", "pk: id"}));
  EXPECT_EQ(Columns(db, "enums"), (std::vector<std::string>{"name VARCHAR(512)", "value INTEGER", "description TEXT", "pk: name value"}));
  const std::vector<std::string> progress = Columns(db, "progress");
  EXPECT_EQ(progress, (std::vector<std::string>{"runid INTEGER", "time REAL", "best_cost REAL", "pk: runid time"}));
  const std::vector<std::string> runs = Columns(db, "runs");
  ASSERT_GE(runs.size(), 3u);
  EXPECT_EQ(std::vector<std::string>(runs.begin(), runs.begin() + 3),
            (std::vector<std::string>{"id INTEGER", "experimentid INTEGER", "plannerid INTEGER"}));
  for (const char* column : {"time REAL", "solved BOOLEAN", "approximate_solution BOOLEAN", "solution_length REAL",
                             "solution_smoothness REAL", "solution_clearance REAL", "status ENUM", "best_merit REAL",
                             "time_to_best REAL", "success BOOLEAN", "grasp_frame_path_length REAL", "iterations INTEGER",
                             "switches INTEGER", "arm TEXT", "scene TEXT", "object TEXT", "seed INTEGER", "failure TEXT"})
    EXPECT_NE(std::find(runs.begin(), runs.end(), column), runs.end()) << column;
  const std::vector<std::vector<std::string>> foreign = Query(db, "PRAGMA foreign_key_list(runs)");  // ..., table, from, to, ..., on_delete
  ASSERT_EQ(foreign.size(), 2u);
  for (const auto& row : foreign) EXPECT_EQ(row[6], "CASCADE") << row[2];
  EXPECT_EQ(Query(db, "PRAGMA foreign_key_list(progress)").at(0).at(2), "runs");
  EXPECT_EQ(Query(db, "SELECT description FROM enums WHERE name = 'status' AND value = 6").at(0).at(0), "Exact solution");

  // Solved runs per planner = table.csv's successes; every trial is a run, one experiment per pair.
  const std::map<std::string, int> csv = CsvSuccesses(dir + "/table.csv");
  EXPECT_EQ(csv, (std::map<std::string, int>{{"single", 0}, {"switchopt", 2}}));
  EXPECT_EQ(DbSolvedRuns(db), csv);
  EXPECT_EQ(Query(db, "SELECT COUNT(*) FROM runs").at(0).at(0), "5");
  EXPECT_EQ(Query(db, "SELECT COUNT(*) FROM experiments").at(0).at(0), "3");

  // One run read back: the second drill trial (3000 ms to finish, 300 ms to best, merit 0.02, solved).
  const auto run = Query(db, "SELECT experiments.name, plannerConfigs.name, runs.time, runs.time_to_best, runs.best_merit, "
                             "runs.solved, runs.approximate_solution, runs.status, runs.seed, runs.failure, "
                             "runs.solution_smoothness, runs.solution_length, runs.id FROM runs "
                             "JOIN experiments ON runs.experimentid = experiments.id "
                             "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id WHERE runs.key = '10/035_power_drill/switchopt/1'");
  ASSERT_EQ(run.size(), 1u);
  EXPECT_EQ(run[0][0], "scene:10/object:035_power_drill");
  EXPECT_EQ(run[0][1], "switchopt");
  EXPECT_DOUBLE_EQ(std::stod(run[0][2]), 3.0);
  EXPECT_DOUBLE_EQ(std::stod(run[0][3]), 0.3);
  EXPECT_DOUBLE_EQ(std::stod(run[0][4]), 0.02);
  EXPECT_EQ(std::vector<std::string>(run[0].begin() + 5, run[0].begin() + 10),
            (std::vector<std::string>{"1", "0", "6", "1", ""}));
  EXPECT_NEAR(std::stod(run[0][10]), M_PI * M_PI / 4, 1e-12);
  // Its progress: the lowest merit so far after each step, in seconds.
  const auto points = Query(db, "SELECT time, best_cost FROM progress WHERE runid = " + run[0][12] + " ORDER BY time");
  ASSERT_EQ(points.size(), 4u);
  const double want[4][2] = {{0.01, 0.5}, {0.02, 0.3}, {0.03, 0.3}, {0.04, 0.02}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(std::stod(points[i][0]), want[i][0]) << i;
    EXPECT_DOUBLE_EQ(std::stod(points[i][1]), want[i][1]) << i;
  }
  // The trial without a reachable grasp: a failed run with no time or merit, status "Invalid goal".
  EXPECT_EQ(Query(db, "SELECT solved, status, time, best_merit, failure FROM runs WHERE key = '10/005_tomato_soup_can/switchopt/1'"),
            (std::vector<std::vector<std::string>>{{"0", "2", "NULL", "NULL", "no_reachable_grasp"}}));
  EXPECT_EQ(Query(db, "SELECT approximate_solution, status FROM runs WHERE key = '10/005_tomato_soup_can/switchopt/0'"),
            (std::vector<std::vector<std::string>>{{"1", "5"}}));
}

// The "lifted in physics" column counts the executed trials' verdicts (the execution is read back from the
// results line; one recorded with only its verdict, as older lines may be, counts too).
TEST(BenchReportTest, ExecutedTrialsFillTheLiftedColumn) {
  const TempDir temp("lifted");
  const std::string dir = temp;
  std::vector<json> lines = {Line(10, "035_power_drill", "switchopt", 0, 0.01, 100, 1000, true),
                             Line(10, "035_power_drill", "switchopt", 1, 0.02, 300, 3000, true),
                             Line(10, "035_power_drill", "switchopt", 2, 0.02, 300, 3000, true)};
  lines[0]["execution"] = {{"success", true}, {"collision", false}, {"object_height_gain_m", 0.1}};
  lines[1]["execution"] = {{"success", false}};
  WriteLines(ResultsPath(dir), lines);
  const MethodRow& all = FindRow(Aggregate(ReadReportInput(ResultsPath(dir)).trials), "all", "switchopt");
  EXPECT_EQ(all.executed, 2);
  EXPECT_EQ(all.lifted, 1);
}

TEST(BenchReportTest, FlagsMismatchedInitialTargetsAndShortCells) {
  std::vector<json> lines = HandMadeLines();
  lines.push_back(Line(10, "035_power_drill", "single", 0, 0.2, 10, 20, false));
  lines.back()["initial_target"] = 8;  // switchopt seed 0 started from 7
  std::vector<TrialSummary> trials;
  for (json& j : lines) {
    j["arm"] = "right";  // the check compares methods whose answers came from the same arm
    trials.push_back(SummaryFromJson(j));
  }
  EXPECT_EQ(InitialTargetMismatches(trials), std::vector<std::string>{"10/035_power_drill/0/right"});
  // Methods whose answers came from different arms started each arm from that arm's own first candidate.
  trials.back().arm = "left";
  EXPECT_TRUE(InitialTargetMismatches(trials).empty());
  // 3 objects x 2 methods = 6 cells; drill/switchopt and soup can/switchopt (no-grasp trial included)
  // have 2 trials, the others fewer.
  EXPECT_EQ(ShortCells(trials, 2).size(), 4u);
  EXPECT_EQ(ShortCells(trials, 1).size(), 2u);  // sugar box/switchopt and soup can/single are empty
}

// The per-arm tables: each arm's own outcome in the trials it ran in; an arm the arm rule did not need is
// left out (neither a success nor a failure), one without a reachable grasp or one that threw is counted
// in its own column.
TEST(BenchReportTest, PerArmTablesLeaveOutArmsThatWereNotNeeded) {
  const TempDir temp("per_arm");
  const std::string dir = temp;
  auto with_arms = [](json j, std::vector<ArmSummary> arms) {
    TrialResult r = TrialResultFromJson(j);
    r.arms = std::move(arms);
    json out = ToJson(r, true);
    out["key"] = j["key"];
    out["tuning"] = j["tuning"];
    return out;
  };
  auto arm = [](const char* name, const char* status, bool success, double merit, const char* error = "") {
    ArmSummary a;
    a.arm = name, a.status = status, a.success = success, a.best_merit = merit, a.error = error;
    return a;
  };
  WriteLines(ResultsPath(dir),
             {with_arms(Line(10, "035_power_drill", "switchopt", 0, 0.004, 100, 1000, true),
                        {arm("right", "planned", true, 0.004), arm("left", "not_needed", false, 0)}),
              with_arms(Line(10, "035_power_drill", "switchopt", 1, 0.005, 100, 1000, true),
                        {arm("right", "planned", false, 0.2), arm("left", "planned", true, 0.005)}),
              with_arms(Line(10, "035_power_drill", "switchopt", 2, 0.006, 100, 1000, true),
                        {arm("right", "error", false, 0, "solver blew up"), arm("left", "planned", true, 0.006)})});
  const std::vector<MethodRow> rows = Aggregate(ReadReportInput(ResultsPath(dir)).trials);
  const MethodRow& right = FindRow(rows, "arm:right", "switchopt");
  EXPECT_EQ(right.trials, 3);
  EXPECT_EQ(right.errors, 1);
  EXPECT_NEAR(right.success_rate_all, 1.0 / 3, 1e-12);
  const MethodRow& left = FindRow(rows, "arm:left", "switchopt");
  EXPECT_EQ(left.trials, 2);  // seed 0's left arm was not needed
  EXPECT_NEAR(left.success_rate_all, 1.0, 1e-12);
  EXPECT_NEAR(left.best_merit.mean, 0.0055, 1e-12);
}

// The time split averages the planned arms only, and its rest is the time to finish less the timed parts.
TEST(BenchReportTest, TimeSplitAveragesPlannedArmsAndTheRestIsWhatIsLeft) {
  auto arm = [](const char* name, const char* status, double finish, double ik, double ceres, double merits,
                double linearize, int steps) {
    ArmSummary a;
    a.arm = name, a.status = status, a.time_to_finish_ms = finish, a.ik_ms = ik;
    a.solve.statistics.subproblem_ms = ceres, a.solve.statistics.evaluate_ms = merits;
    a.solve.statistics.linearize_ms = linearize, a.solve.statistics.steps = steps;
    return a;
  };
  auto trial = [](const char* method, std::vector<ArmSummary> arms) {
    TrialSummary t;
    t.method = method;
    t.arms = std::move(arms);
    return t;
  };
  const std::vector<TrialSummary> trials = {
      trial("switchopt", {arm("right", "planned", 60, 10, 30, 10, 4, 30), arm("left", "not_needed", 55, 9, 1, 1, 1, 1)}),
      trial("switchopt", {arm("right", "planned", 80, 20, 40, 12, 6, 40), arm("left", "no_reachable_grasp", 30, 30, 0, 0, 0, 0)}),
      trial("ompl", {arm("right", "planned", 50, 25, 0, 0.5, 0, 0), arm("left", "planned", 40, 15, 0, 0.5, 0, 0)})};
  const std::vector<TimeSplitRow> rows = TimeSplit(trials);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].method, "switchopt");  // Table I's order
  EXPECT_EQ(rows[0].arms, 2);
  EXPECT_DOUBLE_EQ(rows[0].finish_ms, 70);
  EXPECT_DOUBLE_EQ(rows[0].ik_ms, 15);
  EXPECT_DOUBLE_EQ(rows[0].subproblem_ms, 35);
  EXPECT_DOUBLE_EQ(rows[0].evaluate_ms, 11);
  EXPECT_DOUBLE_EQ(rows[0].linearize_ms, 5);
  EXPECT_DOUBLE_EQ(rows[0].rest_ms, 4);
  EXPECT_DOUBLE_EQ(rows[0].sqp_steps, 35);
  EXPECT_EQ(rows[1].method, "ompl");
  EXPECT_EQ(rows[1].arms, 2);
  EXPECT_DOUBLE_EQ(rows[1].ik_ms, 20);
  EXPECT_DOUBLE_EQ(rows[1].rest_ms, 45 - 20 - 0.5);
  const std::string md = TimeSplitMarkdown(rows);
  EXPECT_NE(md.find("| SwitchOpt (ours) (`switchopt`) | 2 | 70.0 | 15.0 | 35.0 | 11.0 | 5.0 | 4.0 | 35.0 |"), std::string::npos) << md;
  EXPECT_EQ(TimeSplitMarkdown(TimeSplit({trial("single", {arm("right", "error", 5, 0, 0, 0, 0, 0)})})), "");
}

// Every trial counts: a trial that threw is a failure with its own column, not a hidden exclusion.
TEST(BenchReportTest, ErroredTrialsCountAsFailuresInTheirOwnColumn) {
  std::vector<json> lines = HandMadeLines();
  json errored = Line(10, "035_power_drill", "switchopt", 2, 0, 0, 0, false);
  errored["error"] = "Ceres: out of memory";
  errored["failure"] = "error";
  lines.push_back(errored);
  std::vector<TrialSummary> trials;
  for (const json& j : lines) trials.push_back(SummaryFromJson(j));
  const std::vector<MethodRow> rows = Aggregate(trials);
  const MethodRow& all = FindRow(rows, "all", "switchopt");
  EXPECT_EQ(all.trials, 5);
  EXPECT_EQ(all.errors, 1);
  EXPECT_EQ(all.no_grasp, 1);
  EXPECT_EQ(all.best_merit.n, 3);  // merit only of the trials that produced a plan
  EXPECT_NEAR(all.success_rate_all, 2.0 / 5, 1e-12);
  EXPECT_NEAR(all.success_rate_planned, 2.0 / 3, 1e-12);
  ReportInput input;
  input.trials = trials;
  EXPECT_NE(TableMarkdown(input, rows).find("| 40.0% | 5 | 1 | 1 |"), std::string::npos) << TableMarkdown(input, rows);
}

TEST(BenchReportTest, MissingKeysOfTheGridAreNamed) {
  std::vector<TrialSummary> trials;
  for (const json& j : HandMadeLines()) trials.push_back(SummaryFromJson(j));
  // 3 (scene, object) pairs x 2 methods x 2 seeds = 12 keys, 5 recorded.
  const std::vector<std::string> missing = MissingKeys(trials);
  EXPECT_EQ(missing.size(), 7u);
  EXPECT_NE(std::find(missing.begin(), missing.end(), "10/035_power_drill/single/0"), missing.end());
  EXPECT_EQ(std::find(missing.begin(), missing.end(), "10/035_power_drill/switchopt/0"), missing.end());
}

TEST(BenchReportTest, ReportRefusesAnIncompleteGridUnlessAllowed) {
  const TempDir temp("incomplete");
  const std::string dir = temp;
  fs::create_directories(dir + "/r");
  WriteLines(ResultsPath(dir + "/r"), HandMadeLines());
  const RunResult refused = RunCli("report " + dir + "/r --no-plot", dir);
  EXPECT_EQ(refused.code, 1) << refused.err;
  EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
  EXPECT_NE(refused.err.find("7 keys missing"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir + "/r/table.md"));
  EXPECT_EQ(RunCli("report " + dir + "/r --no-plot --allow-incomplete", dir).code, 0);
  EXPECT_TRUE(fs::exists(dir + "/r/table.md"));
}

TEST(ResultsFileTest, TornLastLineIsSkippedAndRepairedOnAppend) {
  const TempDir temp("torn");
  const std::string dir = temp;
  const std::vector<json> lines = HandMadeLines();
  {
    std::ofstream out(ResultsPath(dir));
    out << lines[0].dump() << "\n" << lines[1].dump() << "\n";
    const std::string third = lines[2].dump();
    out << third.substr(0, third.size() / 2);  // what kill -9 in the middle of a write leaves
  }
  ReportInput input = ReadReportInput(ResultsPath(dir));
  EXPECT_EQ(input.trials.size(), 2u);
  EXPECT_EQ(input.skipped_lines, 1);
  json found;
  EXPECT_TRUE(FindResult(ResultsPath(dir), lines[1]["key"], &found));
  EXPECT_EQ(found, lines[1]);
  EXPECT_FALSE(FindResult(ResultsPath(dir), lines[2]["key"], nullptr));  // the torn trial is not done

  ResultsWriter(ResultsPath(dir)).Append(lines[2]);  // the rerun of the torn trial
  input = ReadReportInput(ResultsPath(dir));
  EXPECT_EQ(input.trials.size(), 3u) << "the append must not be glued to the torn line";
  EXPECT_EQ(input.skipped_lines, 1);
  EXPECT_TRUE(FindResult(ResultsPath(dir), lines[2]["key"], nullptr));
  // A second writer of the same key (two `bench --one` of one key at once) records nothing.
  EXPECT_FALSE(ResultsWriter(ResultsPath(dir)).AppendUnlessRecorded(lines[2], lines[2]["key"]));
  EXPECT_EQ(ReadReportInput(ResultsPath(dir)).trials.size(), 3u);
  EXPECT_EQ(ReadReportInput(ResultsPath(dir)).duplicates, 0);
}

TEST(BenchTrialsTest, KeysRoundTripAndEveryMethodSharesTheSeed) {
  const BenchTrial t = ParseTrialKey("10 035_power_drill switchopt 7");
  EXPECT_EQ(t.Key(), "10/035_power_drill/switchopt/7");
  EXPECT_EQ(ParseTrialKey(t.Key()).Key(), t.Key());
  EXPECT_THROW(ParseTrialKey("10/035_power_drill/switchopt"), std::invalid_argument);
  EXPECT_THROW(ParseTrialKey("10/035_power_drill/switchopt/x"), std::invalid_argument);
  EXPECT_EQ(ParseTrialKey("my_table.xml/my_box/switchopt/0").scene, "my_table.xml");  // a scene file's name
  const std::vector<BenchTrial> trials = ExpandTrials({{"10", "25"}, {{"a", "b"}, {"c"}}, {"single", "switchopt"}, 3, 5});
  ASSERT_EQ(trials.size(), 3u * 3u * 2u);
  EXPECT_EQ(trials[0].Key(), "10/a/single/5");
  EXPECT_EQ(trials[1].Key(), "10/a/switchopt/5");
  EXPECT_EQ(trials[2].Key(), "10/a/single/6");
  EXPECT_EQ(trials.back().Key(), "25/c/switchopt/7");
}

// Small enough for seconds on two cores, still every method with switches and restarts (ABIT* uses its
// whole budget: 0.2 s instead of 5).
const std::string kFastFlags = " --grasps 20 --n-it 30 --max-steps 40 --ompl-optimal-time 0.2";

std::map<std::string, json> ResultsByKey(const std::string& dir) {
  std::map<std::string, json> out;
  ForEachResult(ResultsPath(dir), [&](const json& j, int) { out[j["key"]] = j; });
  return out;
}

TEST(BenchCommandTest, SmallBenchEndToEndHasEveryMethodInTheTable) {
  const TempDir temp("e2e");
  const std::string dir = temp;
  const RunResult bench = RunCli("bench --scenes 10 --objects 035_power_drill,005_tomato_soup_can --trials 2 --jobs 2 --out " +
                                     dir + kFastFlags, dir);
  ASSERT_EQ(bench.code, 0) << bench.err;
  const std::map<std::string, json> results = ResultsByKey(dir);
  EXPECT_EQ(Lines(ResultsPath(dir)).size(), 2u * 2u * MethodNames().size());
  EXPECT_EQ(results.size(), 2u * 2u * MethodNames().size());
  for (const auto& [key, j] : results) {
    EXPECT_EQ(j["error"], "") << key;
    // SQP steps for the optimizers; the OMPL peers take none.
    EXPECT_EQ(j["history"].empty(), j["method"].get<std::string>().rfind("ompl", 0) == 0) << key;
    EXPECT_GT(j["joint_path_length"].get<double>(), 0) << key;
  }
  // Every method of one trial index starts each arm from the same target (initial_target is the answer's
  // arm's, so compare where both methods answered with the same arm).
  int compared = 0;
  for (const std::string object : {"035_power_drill", "005_tomato_soup_can"})
    for (const std::string trial : {"0", "1"}) {
      const json& single = results.at("10/" + object + "/single/" + trial);
      const json& switchopt = results.at("10/" + object + "/switchopt/" + trial);
      if (single["arm"] != switchopt["arm"]) continue;
      EXPECT_EQ(single["initial_target"], switchopt["initial_target"]) << object << " " << trial;
      ++compared;
    }
  EXPECT_GE(compared, 1);

  const RunResult report = RunCli("report " + dir, dir);
  ASSERT_EQ(report.code, 0) << report.err;
  const std::string csv = ReadText(dir + "/table.csv");
  const std::string md = ReadText(dir + "/table.md");
  EXPECT_NE(md.find("Tuning flags: `--grasps 20 --max-steps 40 --n-it 30 --ompl-optimal-time 0.2`"), std::string::npos) << md;
  for (const std::string& m : MethodNames()) {
    EXPECT_NE(csv.find("\nall," + m + ",4,0,"), std::string::npos) << m << "\n" << csv;
    EXPECT_NE(csv.find("\nscene:10/object:035_power_drill," + m + ",2,0,"), std::string::npos) << m;
    EXPECT_NE(md.find("(`" + m + "`)"), std::string::npos) << m;
  }
  EXPECT_EQ(DbSolvedRuns(dir + "/benchmark.db"), CsvSuccesses(dir + "/table.csv"));
  EXPECT_EQ(Query(dir + "/benchmark.db", "SELECT COUNT(*) FROM runs").at(0).at(0), std::to_string(results.size()));
  if (std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(dir + "/merit_scene10_power_drill.png")) << report.err;
  }
}

TEST(BenchCommandTest, RerunSkipsFinishedTrialsAndRerunsATornOne) {
  const TempDir temp("rerun");
  const std::string dir = temp;
  const std::string args = "bench --scenes 10 --objects 035_power_drill --methods single,switchopt --trials 2 --out " + dir + kFastFlags;
  ASSERT_EQ(RunCli(args, dir).code, 0);
  ASSERT_EQ(Lines(ResultsPath(dir)).size(), 4u);
  const RunResult again = RunCli(args, dir);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(Lines(ResultsPath(dir)).size(), 4u);
  EXPECT_NE(again.err.find("4 already in"), std::string::npos) << again.err;

  // Tear the last line, as kill -9 mid-write would: the rerun runs exactly that trial again.
  const std::string text = ReadText(ResultsPath(dir));
  const size_t last = text.rfind('\n', text.size() - 2) + 1;
  std::ofstream(ResultsPath(dir), std::ios::trunc) << text.substr(0, last + (text.size() - last) / 2);
  const RunResult repaired = RunCli(args, dir);
  ASSERT_EQ(repaired.code, 0) << repaired.err;
  EXPECT_NE(repaired.err.find("torn"), std::string::npos) << repaired.err;
  EXPECT_NE(repaired.err.find("1 to run"), std::string::npos) << repaired.err;
  EXPECT_EQ(ResultsByKey(dir).size(), 4u);

  // Other tuning flags into the same directory would mix experiments.
  EXPECT_EQ(RunCli("bench --scenes 10 --objects 035_power_drill --trials 1 --out " + dir + " --grasps 21", dir).code, 2);
}

TEST(BenchCommandTest, ListedLinesRunOneTrialEachAndDoNotDependOnJobs) {
  const TempDir temp("list");
  const std::string dir = temp;
  const std::string grid = "--scenes 10 --objects 035_power_drill --methods single,switchopt,multi --trials 1" + kFastFlags;
  const RunResult list = RunCli("bench --list --out " + dir + "/listed " + grid, dir);
  ASSERT_EQ(list.code, 0) << list.err;
  std::istringstream lines(list.out);
  std::vector<std::string> commands;
  for (std::string line; std::getline(lines, line);) commands.push_back(line);
  ASSERT_EQ(commands.size(), 3u);
  EXPECT_NE(commands[0].find(" --one 10/035_power_drill/single/0 "), std::string::npos) << commands[0];
  for (const std::string& c : commands) ASSERT_EQ(RunShell(c, dir).code, 0) << c;
  EXPECT_EQ(RunShell(commands[0], dir).code, 0);  // already recorded: skipped
  EXPECT_EQ(Lines(ResultsPath(dir + "/listed")).size(), 3u);

  // The same trials in one process with two jobs give the same optimization (only timings differ).
  ASSERT_EQ(RunCli("bench --jobs 2 --out " + dir + "/pooled " + grid, dir).code, 0);
  const auto listed = ResultsByKey(dir + "/listed"), pooled = ResultsByKey(dir + "/pooled");
  ASSERT_EQ(pooled.size(), 3u);
  for (const auto& [key, j] : listed) {
    ASSERT_TRUE(pooled.count(key)) << key;
    EXPECT_EQ(j["best_merit"], pooled.at(key)["best_merit"]) << key;
    EXPECT_EQ(j["iterations"], pooled.at(key)["iterations"]) << key;
    EXPECT_EQ(j["switches"], pooled.at(key)["switches"]) << key;
  }
}

TEST(BenchCommandTest, BadInputExitsTwoWithOneLine) {
  const TempDir temp("bad");
  const std::string dir = temp;
  fs::create_directories(dir + "/r");
  WriteLines(ResultsPath(dir + "/r"), HandMadeLines());
  for (const std::string& args : std::vector<std::string>{"bench --scenes 10 --trials 1", "bench --out " + dir + " --trials 0", "bench --out " + dir + " --methods foo",
        "bench --out " + dir + " --scenes 999", "bench --out " + dir + " --scenes 10 --objects no_such_object",
        "bench --out " + dir + " --colour red", "bench --out " + dir + " --n-it 0",
        "bench --out " + dir + " --one 10/035_power_drill/switchopt", "bench --out " + dir + " --one 10/035_power_drill/nope/0",
        "bench --out " + dir + " --one 10/no_such_object/switchopt/0",
        "bench --out " + dir + " --one 10/035_power_drill/switchopt/0 --scenes 10", "report",
        "report " + dir + "/missing", "report " + dir + "/r --min-trials -1", "report " + dir + "/r --colour red"}) {
    const RunResult r = RunCli(args, dir);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(ResultsPath(dir))) << "no trial may have run";
  // --min-trials: too few trials per cell is a failure (exit 1) that writes no table.
  const RunResult short_report = RunCli("report " + dir + "/r --no-plot --min-trials 50", dir);
  EXPECT_EQ(short_report.code, 1) << short_report.err;
  EXPECT_FALSE(fs::exists(dir + "/r/table.md"));
  EXPECT_EQ(RunCli("report " + dir + "/r --no-plot --min-trials 1 --colour", dir).code, 2);
}

}  // namespace
}  // namespace switchopt
