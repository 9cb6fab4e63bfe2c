// `switchopt sequence`: SceneReplica's sequential pick-and-place protocol (tools/cli/sequence_runner.h) over
// scenes x orders x methods, every attempt a line of DIR/results.jsonl. Like `switchopt bench`: reruns
// resume (finished sequences skipped, unfinished ones continued after their last recorded attempt),
// --list prints one self-contained command per sequence for GNU parallel or a Slurm array, --one runs one.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "planner/trial/arm_trial.h"
#include "sim/worker_pool.h"
#include "tools/cli/commands.h"
#include "tools/cli/folder_lock.h"
#include "tools/cli/output_dir.h"
#include "tools/cli/sequence_orders.h"
#include "tools/cli/sequence_replay.h"
#include "tools/cli/sequence_runner.h"
#include "tools/cli/shell_quote.h"
#include "tools/cli/trial_flags.h"

namespace switchopt {
namespace {

using nlohmann::json;
using Recorded = std::map<std::string, std::map<int, json>>;  // sequence key -> position -> line

// The flags that choose sequences: --one names its sequence instead.
const std::set<std::string>& GridFlags() {
  static const std::set<std::string> names = {"scene", "scenes", "order", "orders", "method", "methods", "seed", "jobs", "list"};
  return names;
}

// Flags of this command that change the recorded lines, besides the tuning table's.
const std::set<std::string>& SequenceTuningFlags() {
  static const std::set<std::string> names = {"disturb-distance", "tip-angle"};
  return names;
}

// A folder of sequences never mixes with a folder of `bench` trials: the protocol is part of the tuning.
std::string SequenceTuning(const Flags& flags) {
  const std::string given = GivenTuningFlags(flags, SequenceTuningFlags(), false);
  return "protocol sequence" + (given.empty() ? "" : " " + given);
}

// --x or --xs (a list); `fallback` when neither is given.
std::vector<std::string> OneOrList(Flags& flags, const std::string& one, const std::vector<std::string>& fallback) {
  const auto single = flags.OptionalString(one);
  const std::vector<std::string> list = flags.StringList(one + "s", {});
  if (single && !list.empty()) throw UsageError("--" + one + " and --" + one + "s both given: give one");
  if (single) return {*single};
  std::vector<std::string> out;
  for (const std::string& x : list.empty() ? fallback : list)
    if (std::find(out.begin(), out.end(), x) == out.end()) out.push_back(x);
  return out;
}

void CheckSpec(const SequenceSpec& spec, const SequenceSettings& settings) {
  if (std::find(MethodNames().begin(), MethodNames().end(), spec.method) == MethodNames().end())
    throw UsageError("unknown method '" + spec.method + "' (" + MethodList() + ")");
  ArmsOf(spec.arm);                           // std::invalid_argument: exit 2
  settings.inputs.ScenePath(spec.scene);      // unknown scene: exit 2
  for (const std::string& o : SequenceObjects(spec, settings))  // unknown order, scene without orders: exit 2
    if (!settings.inputs.HasGrasps(o)) throw UsageError(spec.Key() + ": object '" + o + "' has no grasp file");
}

Recorded ReadRecorded(const std::string& dir, const ExperimentId& id, bool allow_mixed_code) {
  Recorded recorded;
  ForEachResult(ResultsPath(dir), [&](const json& j, int number) {
    if (const std::string why = IdentityMismatch(j, id, allow_mixed_code); !why.empty())
      throw UsageError(ResultsPath(dir) + " line " + std::to_string(number) + " holds a result of " + why + MismatchAdvice(why));
    if (j.value("protocol", "") != "sequence" || !j.contains("position") || !j["position"].is_number_integer())
      throw UsageError(ResultsPath(dir) + " line " + std::to_string(number) + " is not a sequence attempt; use another --out");
    recorded[j.value("sequence", "")][j["position"].get<int>()] = j;
  });
  return recorded;
}

int RunOne(const SequenceSpec& spec, const std::string& dir, const SequenceSettings& settings, bool allow_mixed_code) {
  CheckSpec(spec, settings);
  PrepareOutputDir(dir, "--out");
  const FolderLock lock(dir, FolderLock::Mode::kShared);
  ClaimExperimentFolder(dir, settings.id, allow_mixed_code);
  const Recorded recorded = ReadRecorded(dir, settings.id, allow_mixed_code);
  ResultsWriter writer(ResultsPath(dir));
  const auto it = recorded.find(spec.Key());
  RunSequence(spec, settings, dir, it == recorded.end() ? std::map<int, json>{} : it->second, writer);
  return 0;
}

int RunGrid(const std::vector<SequenceSpec>& specs, const std::string& dir, const SequenceSettings& settings,
            int jobs, bool allow_mixed_code) {
  PrepareOutputDir(dir, "--out");
  const FolderLock lock(dir, FolderLock::Mode::kExclusive);
  const Recorded recorded = ReadRecorded(dir, settings.id, allow_mixed_code);  // before the folder is stamped
  ClaimExperimentFolder(dir, settings.id, allow_mixed_code);
  std::vector<SequenceSpec> todo;
  std::vector<std::map<int, json>> done;
  for (const SequenceSpec& s : specs) {
    const auto it = recorded.find(s.Key());
    std::map<int, json> lines = it == recorded.end() ? std::map<int, json>{} : it->second;
    if (static_cast<int>(lines.size()) >= static_cast<int>(SequenceObjects(s, settings).size())) continue;
    todo.push_back(s);
    done.push_back(std::move(lines));
  }
  std::fprintf(stderr, "sequence: %zu sequences, %zu finished in %s, %zu to run (jobs %d)\n", specs.size(),
               specs.size() - todo.size(), ResultsPath(dir).c_str(), todo.size(), jobs);
  ResultsWriter writer(ResultsPath(dir));
  std::atomic<int> failed{0};
  WorkerPool pool(jobs);
  pool.ParallelFor(static_cast<int>(todo.size()), jobs, [&](int, int i) {
    try {
      RunSequence(todo[i], settings, dir, done[i], writer);
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::exception& e) {
      ++failed;
      std::fprintf(stderr, "%s: NOT FINISHED: %s\n", todo[i].Key().c_str(), e.what());
    }
  });
  if (failed) std::fprintf(stderr, "sequence: %d sequences could not finish; rerun to resume them\n", failed.load());
  return failed ? 1 : 0;
}

}  // namespace

int RunSequenceCommand(Flags& flags) {
  if (const std::optional<std::string> replay = flags.OptionalString("replay")) {
    // --replay DIR [--key PREFIX] [--jobs N] [physics flags]: re-executes DIR's planned attempts, no planning.
    TrialOptions o;
    ReadTrialTuningFlags(flags, &o);
    const std::string prefix = flags.String("key", "");
    const int jobs = static_cast<int>(flags.Int("jobs", 1, 1, 256));
    flags.Finish();
    if (!std::filesystem::exists(ResultsPath(*replay))) throw UsageError("--replay: no " + ResultsPath(*replay));
    const ReplayCounts c = ReplaySequenceFolder(*replay, prefix, o.pick_and_place, jobs);
    return c.attempts > 0 ? 0 : 1;
  }
  const std::string dir = flags.String("out", "");
  const std::optional<std::string> one = flags.OptionalString("one");
  const bool allow_mixed_code = flags.Bool("allow-mixed-code");
  SequenceSettings settings;
  ReadTrialTuningFlags(flags, &settings.base);
  settings.disturb_distance_m = flags.Double("disturb-distance", settings.disturb_distance_m, 1e-6, 1.0);
  settings.tip_angle_deg = flags.Double("tip-angle", settings.tip_angle_deg, 1e-6, 180.0);
  if (!flags.given().count("out")) throw UsageError("--out DIR is required");
  CheckOutputDirUsable(dir, "--out");
  if (one) {
    for (const auto& [name, value] : flags.given())
      if (GridFlags().count(name)) throw UsageError("--one runs one sequence; --" + name + " does not apply");
    settings.inputs = ReadBenchInputs(flags, true);
    flags.Finish();
    if (const std::string e = settings.Validate(); !e.empty()) throw UsageError(e);
    settings.id = CurrentExperiment(SequenceTuning(flags), settings.inputs.Identity());
    return RunOne(ParseSequenceKey(*one), dir, settings, allow_mixed_code);
  }
  const std::optional<std::string> scene = flags.OptionalString("scene");
  const bool scene_flags = flags.given().count("scenes") || flags.given().count("scene-file") || flags.given().count("scene-files");
  if (scene && scene_flags) throw UsageError("--scene and --scenes/--scene-file/--scene-files both given: give one");
  settings.inputs = ReadBenchInputs(flags, false);
  if (scene) {
    settings.inputs.ScenePath(*scene);  // unknown id: exit 2
    settings.inputs.scenes = {*scene};
  } else if (!scene_flags) {  // every shipped scene that has SceneReplica's orders
    settings.inputs.scenes.clear();
    const std::vector<int> shipped = AvailableScenes();
    for (int id : SceneReplicaSequenceScenes())
      if (std::find(shipped.begin(), shipped.end(), id) != shipped.end()) settings.inputs.scenes.push_back(std::to_string(id));
  }
  const std::vector<std::string> orders = OneOrList(flags, "order", SequenceOrderNames());
  const std::vector<std::string> methods = OneOrList(flags, "method", {"switchopt"});
  const uint64_t seed = static_cast<uint64_t>(flags.Int("seed", 0, 0, 1L << 61));
  const int jobs = static_cast<int>(flags.Int("jobs", 1, 1, 256));
  const bool list = flags.Bool("list");
  flags.Finish();
  if (const std::string e = settings.Validate(); !e.empty()) throw UsageError(e);
  settings.id = CurrentExperiment(SequenceTuning(flags), settings.inputs.Identity());
  if (jobs > 1 && !flags.given().count("threads")) settings.base.threads = 1;

  std::vector<SequenceSpec> specs;
  for (const std::string& s : settings.inputs.scenes)
    for (const std::string& o : orders)
      for (const std::string& m : methods) {
        SequenceSpec spec{s, o, m, settings.base.arm, seed};
        CheckSpec(spec, settings);
        specs.push_back(spec);
      }
  if (list) {
    std::string forwarded = GivenTuningFlags(flags, SequenceTuningFlags(), true);
    if (!flags.given().count("threads")) forwarded = "--threads 1" + (forwarded.empty() ? "" : " " + forwarded);
    for (const auto& [name, value] : settings.inputs.ForwardedFlags()) forwarded += " --" + name + " " + ShellQuote(value);
    if (allow_mixed_code) forwarded += " --allow-mixed-code";
    const std::string self = SelfCommand();
    const std::string out = std::filesystem::absolute(dir).lexically_normal().string();
    for (const SequenceSpec& s : specs)
      std::printf("%s sequence --out %s --one %s %s\n", self.c_str(), ShellQuote(out).c_str(), ShellQuote(s.Key()).c_str(),
                  forwarded.c_str());
    return 0;
  }
  return RunGrid(specs, dir, settings, jobs, allow_mixed_code);
}

}  // namespace switchopt
