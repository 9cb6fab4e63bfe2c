#include "tools/cli/benchmark_db.h"

#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <variant>
#include <vector>

#include "planner/path/path_smoothness.h"
#include "planner/trial_data/trial_result_json.h"
#include "tools/cli/bench_report.h"
#include "tools/cli/results_file.h"

namespace switchopt {
namespace {

// One recorded trial: the report's summary (so `solved` counts what table.csv counts) and the full result.
struct Run {
  TrialSummary summary;
  TrialResult result;
  std::string tuning, code_version, data_fingerprint;
};

std::vector<Run> ReadRuns(const std::string& results_path) {
  std::vector<Run> runs;
  std::set<std::string> seen;
  ForEachResult(results_path, [&](const nlohmann::json& line, int) {
    if (!seen.insert(line["key"].get<std::string>()).second) return;  // as ReadReportInput: the first line counts
    TrialResult result = TrialResultFromJson(line);
    TrialSummary summary = SummaryFromResult(line, result);
    runs.push_back({std::move(summary), std::move(result), line.value("tuning", ""),
                    line.value("code_version", "(not recorded)"), line.value("data_fingerprint", "(not recorded)")});
  }, /*warn=*/false);
  return runs;
}

// ------------------------------------------------------------------------------------------------ SQLite

using Value = std::variant<std::monostate, long long, double, std::string>;  // monostate: NULL

Value Real(double v) { return std::isfinite(v) ? Value(v) : Value(); }
Value Int(long long v) { return Value(v); }
Value Text(const std::string& v) { return Value(v); }

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) Fail("cannot prepare '" + sql + "'");
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Binds `values` to ?1.., runs the statement once and resets it for the next row.
  void Run(const std::vector<Value>& values) {
    for (size_t i = 0; i < values.size(); ++i) Bind(static_cast<int>(i) + 1, values[i]);
    if (sqlite3_step(stmt_) != SQLITE_DONE) Fail("cannot insert");
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }

 private:
  void Bind(int index, const Value& v) {
    int rc = SQLITE_OK;
    if (std::holds_alternative<std::monostate>(v)) rc = sqlite3_bind_null(stmt_, index);
    else if (const long long* i = std::get_if<long long>(&v)) rc = sqlite3_bind_int64(stmt_, index, *i);
    else if (const double* d = std::get_if<double>(&v)) rc = sqlite3_bind_double(stmt_, index, *d);
    else rc = sqlite3_bind_text(stmt_, index, std::get<std::string>(v).c_str(), -1, SQLITE_TRANSIENT);
    if (rc != SQLITE_OK) Fail("cannot bind a value");
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error(path_ + ": " + what + ": " + sqlite3_errmsg(db_));
  }

  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string path_;
};

class Database {
 public:
  explicit Database(const std::string& path) : path_(path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
      const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      throw std::runtime_error("cannot create '" + path + "': " + why);
    }
  }
  ~Database() { sqlite3_close(db_); }
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void Exec(const std::string& sql) {
    char* error = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
      const std::string why = error ? error : sqlite3_errmsg(db_);
      sqlite3_free(error);
      throw std::runtime_error(path_ + ": " + why);
    }
  }
  Statement Prepare(const std::string& sql) { return Statement(db_, sql, path_); }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

// ------------------------------------------------------------------------------------------------ schema

// OMPL 1.5's tables (ompl_benchmark_statistics.py); the run and progress properties are added as columns.
constexpr const char* kSchema = R"sql(
PRAGMA foreign_keys = ON;
CREATE TABLE experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512), totaltime REAL, timelimit REAL,
  memorylimit REAL, runcount INTEGER, version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT, date DATETIME,
  seed VARCHAR(24), setup TEXT);
CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512) NOT NULL, settings TEXT);
CREATE TABLE enums (name VARCHAR(512), value INTEGER, description TEXT, PRIMARY KEY (name, value));
)sql";

// ompl::base::PlannerStatus::StatusType in order, described as OMPL's asString() does (1.5.2 says "Unknown
// status" for ABORT too; here it is named).
const std::vector<std::string>& StatusDescriptions() {
  static const std::vector<std::string> d = {"Unknown status", "Invalid start", "Invalid goal", "Unrecognized goal type",
                                             "Timeout", "Approximate solution", "Exact solution", "Crash", "Abort"};
  return d;
}
enum Status { kInvalidGoal = 2, kApproximate = 5, kExact = 6, kCrash = 7 };

bool HasPlan(const Run& r) { return !r.summary.no_grasp && !r.summary.error; }
Value PlanReal(const Run& r, double v) { return HasPlan(r) ? Real(v) : Value(); }
Value PlanInt(const Run& r, long long v) { return HasPlan(r) ? Int(v) : Value(); }

int StatusOf(const Run& r) {
  if (r.summary.no_grasp) return kInvalidGoal;
  if (r.summary.error) return kCrash;
  return r.summary.success ? kExact : kApproximate;
}

std::string Failure(const Run& r) {
  return r.summary.no_grasp ? "no_reachable_grasp" : r.summary.error ? "error" : "";
}

struct RunColumn {
  const char* name;
  const char* type;  // the declared type, as OMPL's log names it (REAL, INTEGER, BOOLEAN, ENUM) or TEXT
  std::function<Value(const Run&)> value;
};

const std::vector<RunColumn>& RunColumns() {
  static const std::vector<RunColumn> columns = {
      // OMPL's run properties.
      {"time", "REAL", [](const Run& r) { return PlanReal(r, r.result.time_to_finish_ms / 1000.0); }},
      {"solved", "BOOLEAN", [](const Run& r) { return Int(r.summary.success); }},
      {"approximate_solution", "BOOLEAN", [](const Run& r) { return Int(HasPlan(r) && !r.summary.success); }},
      {"solution_length", "REAL", [](const Run& r) { return PlanReal(r, r.result.joint_path_length); }},
      {"solution_smoothness", "REAL",
       [](const Run& r) { return HasPlan(r) && !r.result.trajectory.empty() ? Real(PathSmoothness(r.result.trajectory)) : Value(); }},
      {"solution_clearance", "REAL", [](const Run& r) { return PlanReal(r, r.result.min_distance_m); }},
      {"status", "ENUM", [](const Run& r) { return Int(StatusOf(r)); }},
      // Ours.
      {"best_merit", "REAL", [](const Run& r) { return PlanReal(r, r.result.best_merit); }},
      {"time_to_best", "REAL", [](const Run& r) { return PlanReal(r, r.result.time_to_best_ms / 1000.0); }},
      {"success", "BOOLEAN", [](const Run& r) { return Int(r.summary.success); }},
      {"grasp_frame_path_length", "REAL", [](const Run& r) { return PlanReal(r, r.result.cartesian_path_length_m); }},
      {"max_joint_jerk", "REAL", [](const Run& r) { return PlanReal(r, r.result.max_joint_jerk); }},
      {"joint_turning", "REAL",
       [](const Run& r) { return HasPlan(r) && r.result.joint_turning_rad ? Real(*r.result.joint_turning_rad) : Value(); }},
      {"ompl_status", "TEXT", [](const Run& r) { return r.result.ompl ? Text(r.result.ompl->status) : Value(); }},
      {"ompl_simplify_converged", "BOOLEAN",
       [](const Run& r) { return r.result.ompl ? Int(r.result.ompl->simplify_converged) : Value(); }},
      {"iterations", "INTEGER", [](const Run& r) { return PlanInt(r, r.result.iterations); }},
      {"switches", "INTEGER", [](const Run& r) { return PlanInt(r, static_cast<long long>(r.result.switches.size())); }},
      {"collision_free", "BOOLEAN", [](const Run& r) { return PlanInt(r, r.result.collision_free); }},
      {"lifted", "BOOLEAN", [](const Run& r) { return r.summary.lifted < 0 ? Value() : Int(r.summary.lifted); }},
      {"arm", "TEXT", [](const Run& r) { return Text(r.result.arm); }},
      {"scene", "TEXT", [](const Run& r) { return Text(r.summary.scene); }},
      {"object", "TEXT", [](const Run& r) { return Text(r.summary.object); }},
      {"seed", "INTEGER", [](const Run& r) { return Int(r.summary.seed); }},
      {"initial_target", "INTEGER", [](const Run& r) { return PlanInt(r, r.result.initial_target); }},
      {"final_target", "INTEGER", [](const Run& r) { return PlanInt(r, r.result.final_target); }},
      {"grasps", "INTEGER", [](const Run& r) { return Int(r.result.grasps); }},
      {"termination", "TEXT", [](const Run& r) { return Text(r.result.termination); }},
      {"failure", "TEXT", [](const Run& r) { return Text(Failure(r)); }},
      {"key", "TEXT", [](const Run& r) { return Text(r.summary.key); }},
  };
  return columns;
}

void CreateTables(Database& db) {
  db.Exec(kSchema);
  std::string runs = "CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER";
  for (const RunColumn& c : RunColumns()) runs += std::string(", ") + c.name + " " + c.type;
  runs += ", FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE"
          ", FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);";
  db.Exec(runs);
  db.Exec("CREATE TABLE progress (runid INTEGER, time REAL, best_cost REAL, PRIMARY KEY (runid, time), "
          "FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);");
}

// ------------------------------------------------------------------------------------------------ rows

std::string Joined(const std::set<std::string>& items, const std::string& prefix) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + prefix + s;
  return out;
}

std::string Tuning(const std::string& t) { return t.empty() ? "(defaults)" : t; }

struct Experiment {
  std::string name;
  std::vector<const Run*> runs;
};

// Experiments in the order their pairs first appear in the results file.
std::vector<Experiment> GroupByPair(const std::vector<Run>& runs) {
  std::vector<Experiment> out;
  std::map<std::string, size_t> index;
  for (const Run& r : runs) {
    const std::string name = "scene:" + r.summary.scene + "/object:" + r.summary.object;
    const auto [it, added] = index.emplace(name, out.size());
    if (added) out.push_back({name, {}});
    out[it->second].runs.push_back(&r);
  }
  return out;
}

std::vector<Value> ExperimentRow(const Experiment& e) {
  std::set<std::string> versions, tunings, fingerprints;
  std::map<std::string, int> per_method;
  double total_s = 0;
  long min_seed = std::numeric_limits<long>::max();
  for (const Run* r : e.runs) {
    versions.insert(r->code_version);
    tunings.insert(Tuning(r->tuning));
    fingerprints.insert(r->data_fingerprint);
    ++per_method[r->summary.method];
    if (HasPlan(*r)) total_s += r->result.time_to_finish_ms / 1000.0;
    min_seed = std::min(min_seed, r->summary.seed);
  }
  int runcount = 0;
  for (const auto& [method, n] : per_method) runcount = std::max(runcount, n);
  const Run& first = *e.runs.front();
  const std::string setup = "scene " + first.summary.scene + ", object " + first.summary.object +
                            "\ntuning flags: " + Joined(tunings, "") + "\ndata fingerprint: " + Joined(fingerprints, "") +
                            "\nsolved: best merit <= the success threshold and the straight-segment path collision-free\n";
  return {Text(e.name), Real(total_s), Value(), Value(), Int(runcount), Text(Joined(versions, "switchopt ")),
          Value(), Value(), Value(), Text(std::to_string(min_seed)), Text(setup)};
}

std::string PlannerSettings(const std::string& method, const std::vector<Run>& runs) {
  std::set<std::string> tunings;
  for (const Run& r : runs)
    if (r.summary.method == method) tunings.insert(Tuning(r.tuning));
  return "display name = " + MethodDisplayName(method) + ";tuning flags = " + Joined(tunings, "") +
         ";other values = their defaults (switchopt help);";
}

// (time s, lowest merit so far) after every SQP step; one point at time_to_best for a plan without steps.
std::vector<std::pair<double, double>> Progress(const Run& r) {
  std::vector<std::pair<double, double>> out;
  if (!HasPlan(r)) return out;
  if (r.result.history.empty()) return {{r.result.time_to_best_ms / 1000.0, r.result.best_merit}};
  double best = std::numeric_limits<double>::infinity();
  for (const IterationRecord& it : r.result.history) {
    best = std::min(best, it.merit);
    const double t = it.wall_ms / 1000.0;
    if (!out.empty() && out.back().first >= t) out.back().second = best;  // (runid, time) is the key
    else out.push_back({t, best});
  }
  return out;
}

BenchmarkDbCounts Fill(Database& db, const std::vector<Run>& runs) {
  BenchmarkDbCounts counts;
  db.Exec("BEGIN;");
  CreateTables(db);
  {
    Statement e = db.Prepare("INSERT INTO enums VALUES (?1, ?2, ?3);");
    for (size_t v = 0; v < StatusDescriptions().size(); ++v)
      e.Run({Text("status"), Int(static_cast<long long>(v)), Text(StatusDescriptions()[v])});
  }
  std::map<std::string, long long> planner_ids;
  {
    Statement p = db.Prepare("INSERT INTO plannerConfigs (id, name, settings) VALUES (?1, ?2, ?3);");
    for (const Run& r : runs)
      if (!planner_ids.count(r.summary.method)) {
        const long long id = static_cast<long long>(planner_ids.size()) + 1;
        planner_ids[r.summary.method] = id;
        p.Run({Int(id), Text(r.summary.method), Text(PlannerSettings(r.summary.method, runs))});
      }
  }
  std::string insert_run = "INSERT INTO runs (id, experimentid, plannerid", placeholders = "?1, ?2, ?3";
  for (size_t i = 0; i < RunColumns().size(); ++i) {
    insert_run += std::string(", ") + RunColumns()[i].name;
    placeholders += ", ?" + std::to_string(i + 4);
  }
  Statement experiment = db.Prepare(
      "INSERT INTO experiments (id, name, totaltime, timelimit, memorylimit, runcount, version, hostname, cpuinfo, date, "
      "seed, setup) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12);");
  Statement run = db.Prepare(insert_run + ") VALUES (" + placeholders + ");");
  Statement progress = db.Prepare("INSERT INTO progress (runid, time, best_cost) VALUES (?1, ?2, ?3);");
  long long run_id = 0;
  for (const Experiment& e : GroupByPair(runs)) {
    const long long experiment_id = ++counts.experiments;
    std::vector<Value> row = ExperimentRow(e);
    row.insert(row.begin(), Int(experiment_id));
    experiment.Run(row);
    for (const Run* r : e.runs) {
      std::vector<Value> values = {Int(++run_id), Int(experiment_id), Int(planner_ids.at(r->summary.method))};
      for (const RunColumn& c : RunColumns()) values.push_back(c.value(*r));
      run.Run(values);
      for (const auto& [t, best] : Progress(*r)) {
        progress.Run({Int(run_id), Real(t), Real(best)});
        ++counts.progress_points;
      }
    }
  }
  db.Exec("COMMIT;");
  counts.planners = static_cast<int>(planner_ids.size());
  counts.runs = static_cast<int>(run_id);
  return counts;
}

}  // namespace

BenchmarkDbCounts WriteBenchmarkDb(const std::string& results_path, const std::string& db_path) {
  const std::vector<Run> runs = ReadRuns(results_path);
  const std::string temp = db_path + ".tmp." + std::to_string(getpid());
  std::remove(temp.c_str());
  try {
    BenchmarkDbCounts counts;
    {
      Database db(temp);
      counts = Fill(db, runs);
    }  // closed before the rename
    if (std::rename(temp.c_str(), db_path.c_str()) != 0)
      throw std::runtime_error("cannot rename '" + temp + "' to '" + db_path + "'");
    return counts;
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
}

}  // namespace switchopt
