#include "tools/cli/sequence_runner.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "models/angles.h"
#include "models/content_hash.h"
#include "models/output_file.h"
#include "tools/cli/bench_inputs.h"
#include "tools/cli/flags.h"
#include "planner/trial/arm_trial.h"
#include "sim/settled_scene.h"
#include "tools/cli/sequence_orders.h"

namespace switchopt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// An object whose origin lies this far below the table surface, or outside the top's footprint, has left
// the table (fell off, or dropped beside it at the drop-off): it leaves the scene.
constexpr double kBelowTableM = 0.05;

std::string SequenceFolder(const SequenceSpec& spec) {
  std::string name = spec.Key();
  for (char& c : name)
    if (c == '/') c = '_';
  return "scenes/" + name;
}

bool OnTable(const World& world, const ObjectPose& p) {
  return OverTableTop(world, p.position) && p.position[2] > world.table_height_m() - kBelowTableM;
}

double Distance(const ObjectPose& a, const ObjectPose& b) {
  double s = 0;
  for (int i = 0; i < 3; ++i) s += (a.position[i] - b.position[i]) * (a.position[i] - b.position[i]);
  return std::sqrt(s);
}

// The angle (deg) between the object's body z axes in the two poses.
double TipAngleDeg(const ObjectPose& a, const ObjectPose& b) {
  auto up = [](const ObjectPose& p) {
    const double w = p.quat_wxyz[0], x = p.quat_wxyz[1], y = p.quat_wxyz[2], z = p.quat_wxyz[3];
    const double n = w * w + x * x + y * y + z * z;
    return std::array<double, 3>{2 * (x * z + w * y) / n, 2 * (y * z - w * x) / n, 1 - 2 * (x * x + y * y) / n};
  };
  const auto ua = up(a), ub = up(b);
  const double c = ua[0] * ub[0] + ua[1] * ub[1] + ua[2] * ub[2];
  return std::acos(std::max(-1.0, std::min(1.0, c))) * 180.0 / kPi;
}

json TrajectoryJson(const std::vector<JointVector>& trajectory) {
  json out = json::array();
  for (const JointVector& q : trajectory) out.push_back(std::vector<double>(q.data(), q.data() + q.size()));
  return out;
}

// Where one attempt starts: its scene file, and whether that is the sequence's own scene (position 1).
struct AttemptScene {
  std::string path;
  bool original = true;
};

// Plans, executes and records attempt `position` (1-based) of `object`; writes the scene it leaves.
json RunAttempt(const SequenceSpec& spec, const SequenceSettings& settings, int position, const std::string& object,
                const AttemptScene& scene, const std::string& dir, AttemptScene* next) {
  const auto wall_start = std::chrono::steady_clock::now();
  TrialOptions o = settings.base;
  if (scene.original) {
    settings.inputs.SelectScene(spec.scene, &o);
  } else {
    o.scene = kSceneFromFile;
    o.scene_file = scene.path;
  }
  o.object = object;
  o.method = spec.method;
  o.arm = spec.arm;
  o.seed = spec.seed;
  o.grasp_file = settings.inputs.GraspFileFor(object);
  const TrialWorlds worlds(scene.path, o.arm, o.problem.query_distance_m);
  const World& world = worlds.Any();
  const std::vector<ObjectPose> before = ObjectPoses(world, world.start_qpos());
  std::vector<ObjectPose> after = before;

  json line;
  line["protocol"] = "sequence";
  line["key"] = spec.Key() + "/" + std::to_string(position);
  line["sequence"] = spec.Key();
  line["scene"] = spec.scene;
  line["order"] = spec.order;
  line["position"] = position;
  line["object"] = object;
  line["method"] = spec.method;
  line["arm_option"] = spec.arm;
  line["seed"] = spec.seed;
  line["scene_before"] = scene.original ? spec.scene : fs::relative(scene.path, dir).string();
  // The folder keeps every scene an attempt planned in, the sequence's own one included, so that a report
  // can re-execute any attempt (report --render) without the original files.
  const std::string before_rel = scene.original ? SequenceFolder(spec) + "/before_1.xml" : fs::relative(scene.path, dir).string();
  if (scene.original) WriteFileAtomically(dir + "/" + before_rel, ReadInputFile(scene.path, "scene file"));
  line["scene_before_file"] = before_rel;
  line["scene_before_hash"] = world.scene_hash();
  bool present = false;
  for (const ObjectPose& p : before) present = present || p.name == object;
  line["present"] = present;
  bool planned = false, grasped = false, placed = false;
  std::string failure;
  if (!present) failure = "not on the table any more (it left during an earlier attempt)";
  try {
    if (present) {
      const TrialResult r = RunArmTrial(worlds, o);
      planned = r.success;
      line["arm"] = r.arm;
      line["planning_time_ms"] = r.time_to_finish_ms;
      line["best_merit"] = r.best_merit;
      line["grasps"] = r.grasps;
      line["final_opening_m"] = r.final_opening_m;
      line["trajectory"] = TrajectoryJson(r.trajectory);
      if (!planned) {
        failure = "planning: " + (r.first_collision.empty() ? "best merit above the success threshold" : r.first_collision);
      } else {
        const auto physics_start = std::chrono::steady_clock::now();
        const PickAndPlaceResult p = ExecutePickAndPlace(worlds.Get(r.arm), r.trajectory, object, r.final_opening_m, settings.base.pick_and_place);
        // Wall time of the physics alone (the rest of wall_time_s is planning, loading and writing).
        line["physics_wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - physics_start).count();
        grasped = p.held_after_lift;
        placed = p.released_at_drop_off;
        failure = p.failure_reason;
        after = p.final_poses;
        for (const ObjectPose& pose : after)
          if (pose.name == object) line["object_final_position"] = pose.position;
        line["collision"] = p.execution.collision;
        line["collisions"] = p.execution.collisions;
        line["object_height_gain_m"] = p.execution.object_height_gain_m;
        line["sim_time_s"] = p.execution.sim_time_s;
      }
    }
  } catch (const NoReachableGrasp& e) {
    failure = std::string("planning: no reachable grasp: ") + e.what();
  } catch (const std::invalid_argument&) {
    throw;  // bad options: a usage error of the whole run
  } catch (const std::exception& e) {
    failure = std::string("error: ") + e.what();
  }
  line["planned"] = planned;
  line["grasped"] = grasped;
  line["placed"] = placed;
  line["failure"] = failure;

  // What this attempt did to the others, and the scene it leaves.
  std::vector<ObjectPose> keep;
  std::vector<std::string> remove, disturbed, left_table;
  for (size_t i = 0; i < after.size(); ++i) {
    const bool on_table = OnTable(world, after[i]);
    if (on_table) keep.push_back(after[i]);
    else remove.push_back(after[i].name);
    if (after[i].name == object) continue;
    if (!on_table) left_table.push_back(after[i].name);
    if (!on_table || Distance(before[i], after[i]) > settings.disturb_distance_m ||
        TipAngleDeg(before[i], after[i]) > settings.tip_angle_deg)
      disturbed.push_back(after[i].name);
  }
  line["disturbed"] = disturbed;
  line["left_table"] = left_table;
  const std::string text = SettledSceneXml(ReadInputFile(scene.path, "scene file"), scene.path, keep, remove,
                                           "switchopt sequence " + spec.Key() + ": the scene after attempt " +
                                               std::to_string(position) + " (" + object + ")");
  const std::string after_rel = SequenceFolder(spec) + "/after_" + std::to_string(position) + ".xml";
  WriteFileAtomically(dir + "/" + after_rel, text);
  line["scene_after"] = after_rel;
  line["scene_after_hash"] = ContentHash(text);
  line["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  next->path = dir + "/" + after_rel;
  next->original = false;
  return line;
}

}  // namespace

std::string SequenceSpec::Key() const {
  return scene + "/" + order + "/" + method + "/" + arm + "/" + std::to_string(seed);
}

SequenceSpec ParseSequenceKey(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, '/');) parts.push_back(part);
  SequenceSpec s;
  if (parts.size() != 5 || parts[4].empty() || parts[4].find_first_not_of("0123456789") != std::string::npos ||
      parts[4].size() > 18)
    throw UsageError("sequence key '" + text + "' is not scene/order/method/arm/seed (e.g. 10/nearest_first/switchopt/both/0)");
  for (const std::string& p : parts)
    if (p.empty()) throw UsageError("sequence key '" + text + "' has an empty part");
  s.scene = parts[0];
  s.order = parts[1];
  s.method = parts[2];
  s.arm = parts[3];
  s.seed = std::stoull(parts[4]);
  return s;
}

std::string SequenceSettings::Validate() const {
  if (const std::string e = base.Validate(); !e.empty()) return e;
  if (!(disturb_distance_m > 0 && disturb_distance_m <= 1)) return "--disturb-distance must be in (0, 1] m";
  if (!(tip_angle_deg > 0 && tip_angle_deg <= 180)) return "--tip-angle must be in (0, 180] deg";
  return "";
}

std::vector<std::string> SequenceObjects(const SequenceSpec& spec, const SequenceSettings& settings) {
  if (IsSceneId(spec.scene)) return SceneReplicaOrder(std::stoi(spec.scene), spec.order);
  const TrialWorlds worlds(settings.inputs.ScenePath(spec.scene), "right", settings.base.problem.query_distance_m);
  return SceneFileOrder(worlds.Any(), spec.order);
}

int RunSequence(const SequenceSpec& spec, const SequenceSettings& settings, const std::string& dir,
                const std::map<int, json>& recorded, ResultsWriter& writer) {
  const std::vector<std::string> objects = SequenceObjects(spec, settings);
  fs::create_directories(dir + "/" + SequenceFolder(spec));
  AttemptScene scene{settings.inputs.ScenePath(spec.scene), true};
  int position = 1;
  for (; recorded.count(position); ++position) {  // resume after the last recorded attempt
    const json& line = recorded.at(position);
    const std::string path = dir + "/" + line.value("scene_after", "");
    if (!fs::exists(path) || ContentHash(ReadInputFile(path, "scene file")) != line.value("scene_after_hash", ""))
      throw std::runtime_error(spec.Key() + ": the scene that attempt " + std::to_string(position) + " left (" + path +
                               ") is missing or changed; remove the sequence's lines from results.jsonl to rerun it");
    scene = {path, false};
  }
  int ran = 0;
  for (; position <= static_cast<int>(objects.size()); ++position, ++ran) {
    AttemptScene next;
    const json line = RunAttempt(spec, settings, position, objects[position - 1], scene, dir, &next);
    json stamped = line;
    StampLine(settings.id, &stamped);
    writer.Append(stamped);
    std::fprintf(stderr, "%s: %s planned %d grasped %d placed %d disturbed %zu (%.1f s)%s%s\n",
                 line["key"].get<std::string>().c_str(), objects[position - 1].c_str(), line["planned"].get<bool>(),
                 line["grasped"].get<bool>(), line["placed"].get<bool>(), line["disturbed"].size(),
                 line["wall_time_s"].get<double>(), line["failure"].get<std::string>().empty() ? "" : ": ",
                 line["failure"].get<std::string>().c_str());
    scene = next;
  }
  return ran;
}

}  // namespace switchopt
