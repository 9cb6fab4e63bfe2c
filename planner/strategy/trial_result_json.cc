#include "planner/strategy/trial_result_json.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "models/input_error.h"

namespace switchopt {
namespace {

using nlohmann::json;

json TrajectoryJson(const Trajectory& x) {
  json rows = json::array();
  for (const JointVector& q : x) rows.push_back(std::vector<double>(q.data(), q.data() + kDof));
  return rows;
}

Trajectory TrajectoryFromJson(const json& rows, const char* field) {
  if (!rows.is_array()) throw InputError(std::string("result field '") + field + "' must be an array of rows");
  Trajectory x;
  for (const json& row : rows) {
    if (!row.is_array() || row.size() != kDof)
      throw InputError(std::string("result field '") + field + "' rows must have " + std::to_string(kDof) + " values");
    JointVector q;
    for (int k = 0; k < kDof; ++k) {
      if (!row[k].is_number()) throw InputError(std::string("result field '") + field + "' rows must hold numbers");
      q[k] = row[k].get<double>();
      if (!std::isfinite(q[k])) throw InputError(std::string("result field '") + field + "' has a non-finite value");
    }
    x.push_back(q);
  }
  return x;
}

json ExecutionJson(const ExecutionSummary& e) {
  return {{"success", e.success},
          {"collision", e.collision},
          {"collisions", e.collisions},
          {"max_joint_tracking_error", e.max_joint_tracking_error},
          {"max_cartesian_tracking_error_m", e.max_cartesian_tracking_error_m},
          {"finger_object_contacts_after_close", e.finger_object_contacts_after_close},
          {"object_height_gain_m", e.object_height_gain_m},
          {"object_between_fingers", e.object_between_fingers},
          {"sim_time_s", e.sim_time_s},
          {"wall_time_s", e.wall_time_s},
          {"real_time_factor", e.real_time_factor}};
}

template <typename T>
T Field(const json& j, const char* name) {
  if (!j.contains(name)) throw InputError(std::string("result is missing field '") + name + "'");
  // nlohmann converts a float to an integer by a plain cast, undefined beyond the integer's range.
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>)
    if (!j.at(name).is_number_integer()) throw InputError(std::string("result field '") + name + "' must be an integer");
  try {
    return j.at(name).get<T>();
  } catch (const json::exception&) {
    throw InputError(std::string("result field '") + name + "' has the wrong type");
  }
}

json ArmsJson(const std::vector<ArmSummary>& arms) {
  json out = json::array();
  for (const ArmSummary& a : arms)
    out.push_back({{"arm", a.arm},
                   {"success", a.success},
                   {"best_merit", a.best_merit},
                   {"time_to_best_ms", a.time_to_best_ms},
                   {"time_to_finish_ms", a.time_to_finish_ms},
                   {"iterations", a.iterations},
                   {"termination", a.termination},
                   {"error", a.error}});
  return out;
}

json SolveJson(const SolveRecord& s) {
  const SqpStatistics& c = s.statistics;
  return {{"termination", s.termination},
          {"message", s.message},
          {"steps", c.steps},
          {"accepted_steps", c.accepted_steps},
          {"rejected_steps", c.rejected_steps},
          {"subproblem_solves", c.subproblem_solves},
          {"subproblem_failures", c.subproblem_failures},
          {"penalty_increases", c.penalty_increases},
          {"linearize_ms", c.linearize_ms},
          {"subproblem_ms", c.subproblem_ms},
          {"evaluate_ms", c.evaluate_ms}};
}

SolveRecord SolveFromJson(const json& j) {
  if (!j.is_object()) throw InputError("result field 'solve' must be an object");
  SolveRecord s;
  SqpStatistics& c = s.statistics;
  s.termination = Field<std::string>(j, "termination");
  s.message = Field<std::string>(j, "message");
  c.steps = Field<int>(j, "steps");
  c.accepted_steps = Field<int>(j, "accepted_steps");
  c.rejected_steps = Field<int>(j, "rejected_steps");
  c.subproblem_solves = Field<int>(j, "subproblem_solves");
  c.subproblem_failures = Field<int>(j, "subproblem_failures");
  c.penalty_increases = Field<int>(j, "penalty_increases");
  c.linearize_ms = Field<double>(j, "linearize_ms");
  c.subproblem_ms = Field<double>(j, "subproblem_ms");
  c.evaluate_ms = Field<double>(j, "evaluate_ms");
  return s;
}

}  // namespace

json ToJson(const TrialResult& r, bool with_history) {
  json switches = json::array();
  for (const SwitchRecord& s : r.switches)
    switches.push_back({{"iteration", s.iteration}, {"from", s.from}, {"to", s.to}, {"kind", s.kind}});
  json j = {{"scene", r.scene},
            {"scene_file", r.scene_file},
            {"scene_hash", r.scene_hash},
            {"grasp_file", r.grasp_file},
            {"grasp_hash", r.grasp_hash},
            {"object", r.object},
            {"method", r.method},
            {"seed", r.seed},
            {"grasps", r.grasps},
            {"ik_computed", r.reachable_checked},
            {"grasp_seed", r.grasp_seed},
            {"initial_target", r.initial_target},
            {"final_opening_m", r.final_opening_m},
            {"final_target", r.final_target},
            {"best_merit", r.best_merit},
            {"final_merit", r.final_merit},
            {"time_to_best_ms", r.time_to_best_ms},
            {"time_to_finish_ms", r.time_to_finish_ms},
            {"iterations", r.iterations},
            {"switches", switches},
            {"success", r.success},
            {"collision_free", r.collision_free},
            {"min_distance_m", r.min_distance_m},
            {"first_collision", r.first_collision},
            {"termination", r.termination},
            {"decision_points", r.decision_points},
            {"candidate_evaluations", r.candidate_evaluations},
            {"candidate_eval_ms", r.candidate_eval_ms},
            {"solve", SolveJson(r.solve)},
            {"joint_path_length", r.joint_path_length},
            {"cartesian_path_length_m", r.cartesian_path_length_m},
            {"max_joint_jerk", r.max_joint_jerk},
            {"trajectory", TrajectoryJson(r.trajectory)},
            {"initial_trajectory", TrajectoryJson(r.initial_trajectory)},
            {"error", r.error}};
  json positions = json::array();
  for (const Eigen::Vector3d& p : r.grasp_positions_world) positions.push_back({p.x(), p.y(), p.z()});
  j["grasp_positions_world"] = positions;
  j["arm"] = r.arm;
  j["arms"] = ArmsJson(r.arms);
  if (r.execution) j["execution"] = ExecutionJson(*r.execution);
  if (with_history) {
    json h = json::array();
    for (const IterationRecord& it : r.history)
      h.push_back({it.iteration, it.wall_ms, it.merit, it.cost, it.violation, it.target});
    j["history"] = h;  // rows of [iteration, wall_ms, merit, cost, violation, target]
  }
  return j;
}

namespace {

// Field by field, with errors naming the field; TrialResultFromJson turns JSON-library errors from
// nested values into the same one-line InputError.
TrialResult ParseTrialResult(const json& j) {
  if (!j.is_object()) throw InputError("result must be a JSON object");
  TrialResult r;
  r.scene = Field<int>(j, "scene");
  // Results written before scene and grasp files existed have none of the four: shipped scene, generated grasps.
  for (auto [key, field] : {std::pair{"scene_file", &r.scene_file}, {"scene_hash", &r.scene_hash},
                            {"grasp_file", &r.grasp_file}, {"grasp_hash", &r.grasp_hash}})
    if (j.contains(key)) *field = Field<std::string>(j, key);
  if (r.scene < 0 && (r.scene != -1 || r.scene_file.empty()))
    throw InputError("result field 'scene' is -1 (a scene file) only with a 'scene_file' name, and never below");
  r.object = Field<std::string>(j, "object");
  r.method = Field<std::string>(j, "method");
  r.seed = Field<long>(j, "seed");
  r.grasps = Field<int>(j, "grasps");
  r.initial_target = Field<int>(j, "initial_target");
  r.final_target = Field<int>(j, "final_target");
  r.best_merit = Field<double>(j, "best_merit");
  r.final_merit = Field<double>(j, "final_merit");
  r.time_to_best_ms = Field<double>(j, "time_to_best_ms");
  r.time_to_finish_ms = Field<double>(j, "time_to_finish_ms");
  r.iterations = Field<int>(j, "iterations");
  r.success = Field<bool>(j, "success");
  r.collision_free = Field<bool>(j, "collision_free");
  r.min_distance_m = Field<double>(j, "min_distance_m");
  for (const json& s : Field<json>(j, "switches"))
    r.switches.push_back({Field<int>(s, "iteration"), Field<int>(s, "from"), Field<int>(s, "to"), Field<std::string>(s, "kind")});
  r.trajectory = TrajectoryFromJson(Field<json>(j, "trajectory"), "trajectory");
  if (j.contains("initial_trajectory")) r.initial_trajectory = TrajectoryFromJson(j["initial_trajectory"], "initial_trajectory");
  if (j.contains("grasp_seed")) r.grasp_seed = Field<uint64_t>(j, "grasp_seed");
  if (j.contains("final_opening_m")) r.final_opening_m = j["final_opening_m"].get<double>();
  if (j.contains("grasp_positions_world"))
    for (const json& p : j["grasp_positions_world"])
    {
      if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
        throw InputError("result field 'grasp_positions_world' rows must have 3 numbers");
      r.grasp_positions_world.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
      if (!r.grasp_positions_world.back().allFinite())
        throw InputError("result field 'grasp_positions_world' has a non-finite value");
    }
  if (j.contains("first_collision")) r.first_collision = j["first_collision"].get<std::string>();
  if (j.contains("termination")) r.termination = j["termination"].get<std::string>();
  if (j.contains("error")) r.error = j["error"].get<std::string>();
  if (j.contains("solve")) r.solve = SolveFromJson(j["solve"]);  // results before the solve summary lack it
  r.arm = j.contains("arm") ? Field<std::string>(j, "arm") : "right";  // results before the left arm existed
  if (j.contains("arms"))
    for (const json& a : Field<json>(j, "arms"))
      r.arms.push_back({Field<std::string>(a, "arm"), Field<bool>(a, "success"), Field<double>(a, "best_merit"),
                        Field<double>(a, "time_to_best_ms"), Field<double>(a, "time_to_finish_ms"), Field<int>(a, "iterations"),
                        Field<std::string>(a, "termination"), Field<std::string>(a, "error")});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.joint_path_length = j.value("joint_path_length", nan);
  r.cartesian_path_length_m = j.value("cartesian_path_length_m", nan);
  r.max_joint_jerk = j.value("max_joint_jerk", nan);
  if (j.contains("history"))
    for (const json& h : j["history"]) {
      if (!h.is_array() || h.size() != 6 || !h[0].is_number_integer() || !h[5].is_number_integer())
        throw InputError("result field 'history' rows must be [iteration, wall_ms, merit, cost, violation, target]");
      r.history.push_back({h[0].get<int>(), h[1].get<double>(), h[2].get<double>(), h[3].get<double>(),
                           h[4].get<double>(), h[5].get<int>()});
    }
  return r;
}

}  // namespace

TrialResult TrialResultFromJson(const json& j) {
  try {
    return ParseTrialResult(j);
  } catch (const json::exception& e) {  // a value of the wrong type in an optional field or a nested one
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
