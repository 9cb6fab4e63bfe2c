#include "tools/cli/sequence_replay.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <sstream>

#include "planner/trial/arm_trial.h"
#include "sim/worker_pool.h"
#include "tools/cli/results_file.h"
#include "tools/cli/sequence_render.h"

namespace switchopt {

using nlohmann::json;

ReplayCounts ReplaySequenceFolder(const std::string& dir, const std::string& key_prefix, const PickAndPlaceOptions& pick,
                                  int jobs) {
  std::vector<json> lines;
  ForEachResult(ResultsPath(dir), [&](const json& j, int) {
    if (!j.value("planned", false)) return;
    std::stringstream prefixes(key_prefix);
    for (std::string p; std::getline(prefixes, p, ',');)
      if (j.value("key", "").rfind(p, 0) == 0) return lines.push_back(j);
    if (key_prefix.empty()) lines.push_back(j);
  }, false);
  std::vector<std::string> out(lines.size());
  std::vector<int> state(lines.size(), -1);  // -1 skipped, else grasped + 2 placed
  WorkerPool pool(jobs);
  pool.ParallelFor(static_cast<int>(lines.size()), jobs, [&](int, int i) {
    const json& line = lines[i];
    const std::string key = line.value("key", "");
    try {
      const std::string arm = line.value("arm", "right");
      const TrialWorlds worlds(dir + "/" + line.value("scene_before_file", ""), arm, TrialOptions{}.problem.query_distance_m);
      const PickAndPlaceResult p = ExecutePickAndPlace(worlds.Get(arm), RecordedTrajectory(line.at("trajectory")),
                                                       line.value("object", ""), line.value("final_opening_m", 0.0), pick);
      // Where a held object was lost: the first recorded frame after the hold whose target z fell 5 cm
      // below its z at the end of the hold.
      std::string lost;
      {
        const World& w = worlds.Get(arm);
        const int z = w.model()->jnt_qposadr[w.model()->body_jntadr[w.ObjectBody(line.value("object", ""))]] + 2;
        double z_hold = 0;
        bool after_hold = false;
        for (const ExecutionFrame& f : p.execution.frames) {
          if (f.phase == "hold") z_hold = f.qpos[z], after_hold = true;
          else if (after_hold && f.qpos[z] < z_hold - 0.05 && p.held_after_lift) {
            lost = " lost in " + f.phase + " at t=" + std::to_string(f.t_s);
            break;
          }
        }
      }
      state[i] = (p.held_after_lift ? 1 : 0) + (p.released_at_drop_off ? 2 : 0);
      char buf[512];
      std::snprintf(buf, sizeof(buf), "%s %s: recorded grasped %d placed %d, now grasped %d placed %d%s%s (finger contacts after close %d, height gain %.3f m, sim %.1f s)",
                    key.c_str(), line.value("object", "").c_str(), line.value("grasped", false), line.value("placed", false),
                    p.held_after_lift, p.released_at_drop_off, p.failure_reason.empty() ? "" : ": ",
                    (p.failure_reason + lost).c_str(), p.execution.finger_object_contacts_after_close,
                    p.execution.object_height_gain_m, p.execution.sim_time_s);
      out[i] = buf;
    } catch (const std::exception& e) {
      out[i] = key + ": skipped: " + e.what();
    }
  });
  ReplayCounts c;
  for (size_t i = 0; i < lines.size(); ++i) {
    std::printf("%s\n", out[i].c_str());
    if (state[i] < 0) {
      ++c.skipped;
      continue;
    }
    ++c.attempts;
    const bool g0 = lines[i].value("grasped", false), p0 = lines[i].value("placed", false);
    const bool g1 = state[i] & 1, p1 = state[i] & 2;
    c.grasped_before += g0, c.grasped_now += g1, c.placed_before += p0, c.placed_now += p1;
    c.changed += (g0 != g1 || p0 != p1);
  }
  std::printf("replayed %d planned attempts (%d skipped): grasped %d -> %d, placed %d -> %d, %d changed\n", c.attempts,
              c.skipped, c.grasped_before, c.grasped_now, c.placed_before, c.placed_now, c.changed);
  return c;
}

}  // namespace switchopt
