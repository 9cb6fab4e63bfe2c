#include "tools/cli/sequence_render.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "planner/trial/arm_trial.h"
#include "render/sequence_filmstrip.h"
#include "sim/pick_and_place.h"
#include "tools/cli/flags.h"
#include "tools/cli/results_file.h"

namespace switchopt {
namespace {

using nlohmann::json;

// The last recorded frame of `phase`, or of the last phase before it that ran; the final frame otherwise.
const ExecutionFrame& LastFrameOf(const ExecutionResult& e, const std::vector<std::string>& phases) {
  for (const std::string& phase : phases)
    for (auto it = e.frames.rbegin(); it != e.frames.rend(); ++it)
      if (it->phase == phase) return *it;
  return e.frames.back();
}

}  // namespace

std::vector<JointVector> RecordedTrajectory(const json& j) {
  std::vector<JointVector> out;
  for (const json& q : j) {
    const std::vector<double> v = q.get<std::vector<double>>();
    if (v.size() != kDof) throw std::runtime_error("a recorded trajectory waypoint has " + std::to_string(v.size()) + " joints");
    out.push_back(Eigen::Map<const JointVector>(v.data()));
  }
  return out;
}

std::vector<std::string> RecordedSequences(const std::string& dir) {
  std::set<std::string> keys;
  ForEachResult(ResultsPath(dir), [&](const json& j, int) { keys.insert(j.value("sequence", "")); }, false);
  keys.erase("");
  return {keys.begin(), keys.end()};
}

std::string RenderSequence(const std::string& dir, const std::string& key, const render::FilmstripOptions& options) {
  std::map<int, json> lines;
  ForEachResult(ResultsPath(dir), [&](const json& j, int) {
    if (j.value("sequence", "") == key) lines[j.value("position", 0)] = j;
  }, false);
  if (lines.empty()) throw UsageError("--sequence: " + dir + " holds no sequence '" + key + "'");
  std::vector<std::unique_ptr<TrialWorlds>> worlds;  // alive until the image is written
  std::vector<std::vector<render::SequencePanel>> rows;
  for (const auto& [position, line] : lines) {
    const std::string scene = dir + "/" + line.value("scene_before_file", "");
    if (!std::filesystem::exists(scene)) throw std::runtime_error("the scene file '" + scene + "' is missing");
    const std::string arm = line.value("arm", "right");
    worlds.push_back(std::make_unique<TrialWorlds>(scene, arm, TrialOptions{}.problem.query_distance_m));
    const World& world = worlds.back()->Get(arm);
    const std::string title = std::to_string(position) + ". " + line.value("object", "");
    if (!line.value("planned", false)) {
      std::string why = line.value("failure", "");
      if (why.rfind("planning: ", 0) == 0) why = why.substr(10);
      rows.push_back({{&world, world.start_qpos(), title + "\nnot executed\n" + why.substr(0, why.find(':')).substr(0, 40)}});
      continue;
    }
    const PickAndPlaceResult p = ExecutePickAndPlace(world, RecordedTrajectory(line.at("trajectory")), line.value("object", ""),
                                                     line.value("final_opening_m", 0.0));
    const bool held = p.held_after_lift;
    rows.push_back({{&world, LastFrameOf(p.execution, {"close"}).qpos, title + "\ngrasp"},
                    {&world, LastFrameOf(p.execution, held ? std::vector<std::string>{"swing"} : std::vector<std::string>{"hold"}).qpos,
                     title + (held ? "\nat the drop-off" : "\nnot held")},
                    {&world, p.execution.frames.back().qpos,
                     title + (p.released_at_drop_off ? "\nplaced" : "\n" + p.failure_reason)}});
  }
  std::string name = key;
  std::replace(name.begin(), name.end(), '/', '_');
  const std::string path = dir + "/sequence_" + name + ".png";
  render::WriteSequenceFilmstrip(rows, path, options);
  return path;
}

}  // namespace switchopt
