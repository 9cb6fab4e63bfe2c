#include "tools/cli/sequence_report.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <map>

#include "tools/cli/bench_inputs.h"
#include "tools/cli/results_file.h"
#include "tools/cli/sequence_orders.h"

namespace switchopt {
namespace {

using nlohmann::json;

std::string Fraction(int n, int d) { return std::to_string(n) + "/" + std::to_string(d); }

std::string Seconds(double ms) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", ms / 1000.0);
  return buf;
}

struct Row {
  std::set<std::string> scenes;
  int attempts = 0, planned = 0, grasped = 0, placed = 0, disturbed = 0;
  std::vector<double> planning_ms;
};

// The published results, shared facts scenereplica_all20.md §3: (pipeline, setting, near-to-far, random).
struct Published {
  const char* pipeline;
  const char* setting;
  const char* near_to_far;  // pick-and-place / grasp out of 100
  const char* random;
};
const Published kPublished[] = {
    {"GDRNPP + GraspIt", "real Fetch, perception + MoveIt", "66/69", "62/64"},
    {"PoseRBPF + GraspIt", "real Fetch, perception + MoveIt", "58/64", "59/59"},
    {"PoseCNN + GraspIt", "real Fetch, perception + MoveIt", "47/48", "40/45"},
    {"UCN + Contact-GraspNet", "real Fetch, perception + MoveIt", "60/63", "60/64"},
    {"MSMFormer + Contact-GraspNet", "real Fetch, perception + MoveIt", "57/65", "61/70"},
    {"UCN + 6-DOF GraspNet", "real Fetch, perception + MoveIt", "43/46", "37/40"},
    {"MSMFormer + GraspNet", "real Fetch, perception + MoveIt", "38/41", "36/41"},
    {"MSMFormer top-down", "real Fetch, perception + MoveIt", "56/59", "-"},
    {"Dex-Net 2.0", "real Fetch, perception + MoveIt", "43/51", "-"},
    {"GTO (Fetch), mean planning 11.7 s", "PyBullet, ground-truth poses; \"lifted\" counted", "70", "62"},
    {"GTO (Panda)", "PyBullet, ground-truth poses; \"lifted\" counted", "61", "59"},
    {"OMG-Planner (Panda)", "PyBullet, ground-truth poses; \"lifted\" counted", "58", "54"},
};

}  // namespace

bool IsSequenceFolder(const std::string& dir) {
  json first;
  return FirstResult(ResultsPath(dir), &first) && first.value("protocol", "") == "sequence";
}

SequenceResults ReadSequenceResults(const std::string& path) {
  SequenceResults out;
  out.skipped_lines = ForEachResult(path, [&](const json& j, int number) {
    if (j.value("protocol", "") != "sequence")
      throw std::runtime_error(path + " line " + std::to_string(number) + " is not a sequence attempt");
    SequenceAttempt a;
    try {
      a = SequenceAttemptFromJson(j);
    } catch (const json::exception& e) {
      throw std::runtime_error(path + " line " + std::to_string(number) + ": " + e.what());
    }
    out.tunings.insert(j.value("tuning", ""));
    out.code_versions.insert(j.value("code_version", ""));
    out.attempts.push_back(a);
  });
  return out;
}

std::vector<std::string> IncompleteSequences(const SequenceResults& results) {
  std::map<std::string, std::set<int>> positions;
  std::map<std::string, const SequenceAttempt*> any;
  for (const SequenceAttempt& a : results.attempts) positions[a.sequence].insert(a.position), any[a.sequence] = &a;
  std::vector<std::string> out;
  for (const auto& [key, pos] : positions) {
    const SequenceAttempt& a = *any[key];
    if (!IsSceneId(a.scene)) continue;
    const size_t n = SceneReplicaOrder(std::stoi(a.scene), a.order).size();
    bool whole = pos.size() == n;
    for (size_t k = 1; whole && k <= n; ++k) whole = pos.count(static_cast<int>(k)) > 0;
    if (!whole) out.push_back(key + " (" + std::to_string(pos.size()) + " of " + std::to_string(n) + ")");
  }
  return out;
}

std::string SequenceTableMarkdown(const SequenceResults& results) {
  std::map<std::pair<std::string, std::string>, Row> rows;  // (method, order)
  for (const SequenceAttempt& a : results.attempts) {
    Row& r = rows[{a.method, a.order}];
    r.scenes.insert(a.scene);
    ++r.attempts;
    r.planned += a.planned;
    r.grasped += a.grasped;
    r.placed += a.placed;
    r.disturbed += a.disturbed;
    if (a.planning_time_ms >= 0) r.planning_ms.push_back(a.planning_time_ms);
  }
  std::string md =
      "# SceneReplica pick-and-place sequences\n\n"
      "TIAGo++ in MuJoCo physics, ground-truth poses, this testbed's grasp sets. Each (scene, order) picks its 5\n"
      "objects one after another; a picked object leaves the scene, the others stay where physics left them.\n"
      "Successes are out of 5 x the scenes run (100 for all 20). Grasp success: held between both fingers after\n"
      "the 0.25 m lift; pick-and-place success: released at the drop-off beside the table. Disturbed: other\n"
      "objects moved > 2 cm or tipped by an attempt (summed). Planning time: every attempt that planned.\n\n"
      "| method | order | scenes | planning success | grasp success | pick-and-place success | disturbed objects | planning time [s] mean (median) |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (auto& [key, r] : rows) {
    const int d = r.attempts;
    double mean = 0;
    for (double t : r.planning_ms) mean += t / r.planning_ms.size();
    std::sort(r.planning_ms.begin(), r.planning_ms.end());
    const double median = r.planning_ms.empty() ? 0 : r.planning_ms[r.planning_ms.size() / 2];
    md += "| " + key.first + " | " + key.second + " | " + std::to_string(r.scenes.size()) + " | " + Fraction(r.planned, d) +
          " | " + Fraction(r.grasped, d) + " | " + Fraction(r.placed, d) + " | " + std::to_string(r.disturbed) + " | " +
          (r.planning_ms.empty() ? std::string("-") : Seconds(mean) + " (" + Seconds(median) + ")") + " |\n";
  }
  md += "\n## Beside the published numbers (not like-for-like)\n\n"
        "Pick-and-place / grasp successes (SceneReplica's orders: near-to-far = nearest_first, fixed random = random).\n"
        "Published rows: SceneReplica on a real Fetch with perception, or GTO's released PyBullet results with\n"
        "ground-truth poses, where a \"lifted\" object counts as a success (shared facts scenereplica_all20.md §3).\n"
        "This testbed: a TIAGo++ (0.09 m opening) in MuJoCo with known poses and primitive object models.\n\n"
        "| pipeline | setting | near-to-far | fixed random |\n|---|---|---|---|\n";
  std::map<std::string, std::map<std::string, std::string>> ours;  // method -> order -> "p/g of d"
  for (const auto& [key, r] : rows)
    ours[key.first][key.second] = std::to_string(r.placed) + "/" + std::to_string(r.grasped) +
                                  (r.attempts == 100 ? "" : " (of " + std::to_string(r.attempts) + " attempts)");
  for (const auto& [method, by_order] : ours) {
    auto cell = [&](const char* o) { return by_order.count(o) ? by_order.at(o) : std::string("-"); };
    md += "| " + method + " (this testbed) | TIAGo++, MuJoCo physics, ground-truth poses | " + cell("nearest_first") +
          " | " + cell("random") + " |\n";
  }
  for (const Published& p : kPublished)
    md += std::string("| ") + p.pipeline + " | " + p.setting + " | " + p.near_to_far + " | " + p.random + " |\n";
  md += "\n## Failures\n\n| sequence | position | object | failure |\n|---|---|---|---|\n";
  for (const SequenceAttempt& a : results.attempts)
    if (!a.placed)
      md += "| " + a.sequence + " | " + std::to_string(a.position) + " | " + a.object + " | " +
            (a.failure.size() > 160 ? a.failure.substr(0, 157) + "..." : a.failure) + " |\n";
  if (results.skipped_lines > 0) md += "\n" + std::to_string(results.skipped_lines) + " torn or malformed lines skipped.\n";
  if (results.tunings.size() > 1 || results.code_versions.size() > 1)
    md += "\nThe folder mixes " + std::to_string(results.tunings.size()) + " tunings and " +
          std::to_string(results.code_versions.size()) + " code versions.\n";
  return md;
}

}  // namespace switchopt
