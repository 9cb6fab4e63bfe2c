#include "planner/trial_data/trial_result_json.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "models/input_error.h"
#include "planner/trial_data/json_fields.h"

namespace switchopt {

using nlohmann::json;

// Rows of numbers rather than objects: the trajectories, the grasp positions and the history.

// [[q_0 ... q_kDof-1], ...], every value finite.
template <>
struct JsonCodec<Trajectory> {
  static json Write(const Trajectory& x) {
    json rows = json::array();
    for (const JointVector& q : x) rows.push_back(std::vector<double>(q.data(), q.data() + kDof));
    return rows;
  }
  static void Read(const json& rows, const char* key, Trajectory* x) {
    if (!rows.is_array()) throw InputError(std::string("result field '") + key + "' must be an array of rows");
    x->clear();
    for (const json& row : rows) {
      if (!row.is_array() || row.size() != kDof)
        throw InputError(std::string("result field '") + key + "' rows must have " + std::to_string(kDof) + " values");
      JointVector q;
      for (int k = 0; k < kDof; ++k) {
        if (!row[k].is_number()) throw InputError(std::string("result field '") + key + "' rows must hold numbers");
        q[k] = row[k].get<double>();
        if (!std::isfinite(q[k])) throw InputError(std::string("result field '") + key + "' has a non-finite value");
      }
      x->push_back(q);
    }
  }
};

// [[x, y, z], ...] in m, every value finite.
template <>
struct JsonCodec<std::vector<Eigen::Vector3d>> {
  static json Write(const std::vector<Eigen::Vector3d>& points) {
    json rows = json::array();
    for (const Eigen::Vector3d& p : points) rows.push_back({p.x(), p.y(), p.z()});
    return rows;
  }
  static void Read(const json& rows, const char* key, std::vector<Eigen::Vector3d>* points) {
    points->clear();
    for (const json& p : rows) {
      if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
        throw InputError(std::string("result field '") + key + "' rows must have 3 numbers");
      points->emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
      if (!points->back().allFinite()) throw InputError(std::string("result field '") + key + "' has a non-finite value");
    }
  }
};

// Rows of [iteration, wall_ms, merit, cost, violation, target], as in merit.csv.
template <>
struct JsonCodec<std::vector<IterationRecord>> {
  static json Write(const std::vector<IterationRecord>& history) {
    json rows = json::array();
    for (const IterationRecord& it : history)
      rows.push_back({it.iteration, it.wall_ms, it.merit, it.cost, it.violation, it.target});
    return rows;
  }
  static void Read(const json& rows, const char* key, std::vector<IterationRecord>* history) {
    history->clear();
    for (const json& h : rows) {
      if (!h.is_array() || h.size() != 6 || !h[0].is_number_integer() || !h[5].is_number_integer())
        throw InputError(std::string("result field '") + key +
                         "' rows must be [iteration, wall_ms, merit, cost, violation, target]");
      history->push_back({h[0].get<int>(), h[1].get<double>(), h[2].get<double>(), h[3].get<double>(),
                          h[4].get<double>(), h[5].get<int>()});
    }
  }
};

// The structs written as objects: each field once, for the writer and the reader alike.

template <>
struct JsonFields<SwitchRecord> {
  template <typename Self, typename Visitor>
  static void Visit(Self& s, Visitor& visit) {
    visit("iteration", s.iteration);
    visit("from", s.from);
    visit("to", s.to);
    visit("kind", s.kind);
  }
};
template <>
struct JsonCodec<SwitchRecord> : ObjectCodec<SwitchRecord> {};

// "solve": the record and its SqpStatistics flat in one object.
template <>
struct JsonFields<SolveRecord> {
  template <typename Self, typename Visitor>
  static void Visit(Self& s, Visitor& visit) {
    visit("termination", s.termination);
    visit("message", s.message);
    visit("steps", s.statistics.steps);
    visit("accepted_steps", s.statistics.accepted_steps);
    visit("rejected_steps", s.statistics.rejected_steps);
    visit("subproblem_solves", s.statistics.subproblem_solves);
    visit("subproblem_failures", s.statistics.subproblem_failures);
    visit("penalty_increases", s.statistics.penalty_increases);
    visit("cold_lm_retries", s.statistics.cold_lm_retries, JsonKey::kOptional);  // since the warm LM default
    visit("linearize_ms", s.statistics.linearize_ms);
    visit("subproblem_ms", s.statistics.subproblem_ms);
    visit("evaluate_ms", s.statistics.evaluate_ms);
  }
};
template <>
struct JsonCodec<SolveRecord> : ObjectCodec<SolveRecord> {};

// The per-arm entries; the keys after "error" came with the per-arm record of a trial's whole account.
template <>
struct JsonFields<ArmSummary> {
  template <typename Self, typename Visitor>
  static void Visit(Self& a, Visitor& visit) {
    constexpr JsonKey kOptional = JsonKey::kOptional;
    visit("arm", a.arm);
    visit("success", a.success);
    visit("best_merit", a.best_merit);
    visit("time_to_best_ms", a.time_to_best_ms);
    visit("time_to_finish_ms", a.time_to_finish_ms);
    visit("iterations", a.iterations);
    visit("termination", a.termination);
    visit("error", a.error);
    visit("status", a.status, kOptional);
    visit("rank", a.rank, kOptional);
    visit("ik_computed", a.ik_computed, kOptional);
    visit("ik_ms", a.ik_ms, kOptional);
    visit("decision_points", a.decision_points, kOptional);
    visit("candidate_evaluations", a.candidate_evaluations, kOptional);
    visit("candidate_eval_ms", a.candidate_eval_ms, kOptional);
    visit("solve", a.solve, kOptional);
  }
};
template <>
struct JsonCodec<ArmSummary> : ObjectCodec<ArmSummary> {};

template <>
struct JsonFields<ExecutionSummary> {
  template <typename Self, typename Visitor>
  static void Visit(Self& e, Visitor& visit) {
    // Read back for the report's "lifted in physics" column; only the verdict is required, the
    // measurements are optional so that executions recorded before any of them existed still read.
    constexpr JsonKey kOptional = JsonKey::kOptional;
    visit("success", e.success);
    visit("collision", e.collision, kOptional);
    visit("collisions", e.collisions, kOptional);
    visit("max_joint_tracking_error", e.max_joint_tracking_error, kOptional);
    visit("max_cartesian_tracking_error_m", e.max_cartesian_tracking_error_m, kOptional);
    visit("finger_object_contacts_after_close", e.finger_object_contacts_after_close, kOptional);
    visit("object_height_gain_m", e.object_height_gain_m, kOptional);
    visit("object_between_fingers", e.object_between_fingers, kOptional);
    visit("sim_time_s", e.sim_time_s, kOptional);
    visit("wall_time_s", e.wall_time_s, kOptional);
    visit("real_time_factor", e.real_time_factor, kOptional);
  }
};
template <>
struct JsonCodec<ExecutionSummary> : ObjectCodec<ExecutionSummary> {};

template <>
struct JsonFields<OmplRecord> {
  template <typename Self, typename Visitor>
  static void Visit(Self& o, Visitor& visit) {
    visit("planner", o.planner);
    visit("padding_m", o.padding_m);
    visit("status", o.status);
    visit("simplify_converged", o.simplify_converged);
    visit("plans", o.plans);
    visit("path_vertices", o.path_vertices);
    visit("path_cost", o.path_cost);
    visit("resample", o.resample);
    visit("resample_clear", o.resample_clear);
    visit("approach_fraction", o.approach_fraction);
  }
};
template <>
struct JsonCodec<OmplRecord> : ObjectCodec<OmplRecord> {};

// Optional keys are those results written before them lack; TrialResultFromJson sets the defaults such
// results stand for ("arm" right, the path metrics NaN) before reading.
template <>
struct JsonFields<TrialResult> {
  template <typename Self, typename Visitor>
  static void Visit(Self& r, Visitor& visit) {
    constexpr JsonKey kOptional = JsonKey::kOptional, kWriteOnly = JsonKey::kWriteOnly;
    visit("scene", r.scene);
    visit("scene_file", r.scene_file, kOptional);  // the four: before scene and grasp files existed
    visit("scene_hash", r.scene_hash, kOptional);
    visit("grasp_file", r.grasp_file, kOptional);
    visit("grasp_hash", r.grasp_hash, kOptional);
    visit("object", r.object);
    visit("method", r.method);
    visit("seed", r.seed);
    visit("grasps", r.grasps);
    visit("ik_computed", r.reachable_checked, kWriteOnly);
    visit("ik_ms", r.ik_ms, kWriteOnly);
    visit("grasp_seed", r.grasp_seed, kOptional);
    visit("initial_target", r.initial_target);
    visit("final_opening_m", r.final_opening_m, kOptional);
    visit("final_target", r.final_target);
    visit("best_merit", r.best_merit);
    visit("final_merit", r.final_merit);
    visit("time_to_best_ms", r.time_to_best_ms);
    visit("time_to_finish_ms", r.time_to_finish_ms);
    visit("iterations", r.iterations);
    visit("switches", r.switches);
    visit("success", r.success);
    visit("collision_free", r.collision_free);
    visit("min_distance_m", r.min_distance_m);
    visit("first_collision", r.first_collision, kOptional);
    visit("termination", r.termination, kOptional);
    visit("decision_points", r.decision_points, kWriteOnly);
    visit("candidate_evaluations", r.candidate_evaluations, kWriteOnly);
    visit("candidate_eval_ms", r.candidate_eval_ms, kWriteOnly);
    visit("solve", r.solve, kOptional);  // before the solve summary
    visit("joint_path_length", r.joint_path_length, kOptional);  // before the path metrics
    visit("cartesian_path_length_m", r.cartesian_path_length_m, kOptional);
    visit("max_joint_jerk", r.max_joint_jerk, kOptional);
    visit("joint_turning_rad", r.joint_turning_rad, kOptional);  // before the turning metric
    visit("ompl", r.ompl, kOptional);  // the OMPL peers only, and before this record
    visit("trajectory", r.trajectory);
    visit("initial_trajectory", r.initial_trajectory, kOptional);
    visit("error", r.error, kOptional);
    visit("grasp_positions_world", r.grasp_positions_world, kOptional);
    visit("arm", r.arm, kOptional);   // before the left arm
    visit("arms", r.arms, kOptional);
    visit("execution", r.execution, kOptional);  // absent with --no-execute
    visit("history", r.history, kOptional);       // written only with_history
  }
};

json ToJson(const TrialResult& r, bool with_history) {
  json j = ObjectCodec<TrialResult>::Write(r);
  if (!with_history) j.erase("history");
  return j;
}

namespace {

TrialResult ParseTrialResult(const json& j) {
  if (!j.is_object()) throw InputError("result must be a JSON object");
  TrialResult r;
  r.arm = "right";  // results before the left arm existed planned with the right one
  const double nan = std::numeric_limits<double>::quiet_NaN();  // path metrics not recorded
  r.joint_path_length = r.cartesian_path_length_m = r.max_joint_jerk = nan;
  ObjectCodec<TrialResult>::Read(j, "result", &r);
  if (r.scene < 0 && (r.scene != -1 || r.scene_file.empty()))
    throw InputError("result field 'scene' is -1 (a scene file) only with a 'scene_file' name, and never below");
  return r;
}

}  // namespace

TrialResult TrialResultFromJson(const json& j) {
  try {
    return ParseTrialResult(j);
  } catch (const json::exception& e) {  // a value of the wrong type inside a row
    const std::string what = e.what();
    throw InputError("result has a field of the wrong type (" + what.substr(0, what.find('\n')) + ")");
  }
}

std::string MeritCsv(const TrialResult& r) {
  std::ostringstream out;
  out.precision(9);
  out << "iteration,wall_ms,merit,cost,violation,target\n";
  for (const IterationRecord& it : r.history)
    out << it.iteration << "," << it.wall_ms << "," << it.merit << "," << it.cost << "," << it.violation << ","
        << it.target << "\n";
  return out.str();
}

}  // namespace switchopt
