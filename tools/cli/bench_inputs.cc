#include "tools/cli/bench_inputs.h"

#include <algorithm>
#include <filesystem>

#include "models/content_hash.h"
#include "models/input_error.h"
#include "sim/scene_checks.h"
#include "planner/grasp/grasp_io.h"
#include "planner/trial/trial.h"
#include "sim/world.h"

namespace switchopt {
namespace {

namespace fs = std::filesystem;

std::string Absolute(const std::string& path) { return fs::absolute(path).lexically_normal().string(); }

// --scene-files A,B,... or a single directory: every *.xml in it, by name.
std::vector<std::string> SceneFileList(const std::vector<std::string>& items) {
  if (items.size() != 1 || !fs::is_directory(items.front())) return items;
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(items.front()))
    if (entry.path().extension() == ".xml" && !fs::is_directory(entry.path())) files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw UsageError("--scene-files: the folder '" + items.front() + "' holds no .xml scene file");
  return files;
}

void AddSceneFile(const std::string& path, BenchInputs* in) {
  const std::string label = fs::path(path).filename().string();
  if (!IsValidUtf8(label)) throw InputError("scene file '" + path + "': its name is not valid UTF-8; rename it");
  if (label.empty() || IsSceneId(label) || label.find_first_of(" \t\n,") != std::string::npos)
    throw UsageError("scene file '" + path + "': its name must not be all digits (a shipped id) nor hold spaces or commas");
  if (in->scene_paths.count(label))
    throw UsageError("two scene files are named '" + label + "' ('" + in->scene_paths[label] + "', '" + path +
                     "'): results name scenes by file name, so rename one");
  in->scene_paths[label] = path;
  in->scenes.push_back(label);
  in->hashes[path] = ContentHash(ReadInputFile(path, "scene file", kMaxSceneFileBytes));
}

// Reads, parses and checks one grasp file; records the hash of the bytes it checked. `object` is the
// object the file must hold ("" = any). Returns the file's object.
std::string AddGraspFile(const std::string& path, const std::string& object, BenchInputs* in) {
  if (!IsValidUtf8(fs::path(path).filename().string()))
    throw InputError("grasp file '" + path + "': its name is not valid UTF-8; rename it");
  const std::string bytes = ReadInputFile(path, "grasp file");
  const GraspSet set = GraspSetFromJson(bytes, path);
  if (!object.empty() && set.object != object)
    throw InputError("grasp file '" + path + "': object: the file holds grasps of '" + set.object +
                     "'; in a --grasp-dir the file of object X is X.json");
  if (set.grasps.empty()) throw InputError("grasp file '" + path + "': grasps: empty (a trial needs at least one)");
  in->hashes[path] = ContentHash(bytes);
  return set.object;
}

// The *.json files of a --grasp-dir, sorted.
std::vector<std::string> GraspDirFiles(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".json") names.push_back(entry.path().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> ShippedScenes(Flags& flags, bool files_given) {
  const std::vector<std::string> fallback = files_given ? std::vector<std::string>{}
                                                        : std::vector<std::string>{"10", "25", "27", "33", "148"};
  std::vector<std::string> out;
  for (const std::string& s : flags.StringList("scenes", fallback)) {
    const long id = ParseInt(s, "--scenes");
    if (id < 0) throw UsageError("--scenes: scene ids are >= 0, got " + s);
    switchopt::ScenePath(static_cast<int>(id));  // unknown scene: std::invalid_argument listing the shipped ones
    if (std::find(out.begin(), out.end(), std::to_string(id)) == out.end()) out.push_back(std::to_string(id));
  }
  return out;
}


}  // namespace

BenchInputs ReadBenchInputs(Flags& flags, bool one) {
  BenchInputs in;
  std::vector<std::string> files;
  if (const auto file = flags.OptionalString("scene-file")) files.push_back(*file);
  for (const std::string& f : SceneFileList(flags.StringList("scene-files", {}))) files.push_back(f);
  if (!one) in.scenes = ShippedScenes(flags, !files.empty());
  for (const std::string& f : files) AddSceneFile(f, &in);
  in.grasp_file = flags.String("grasp-file", "");
  in.grasp_dir = flags.String("grasp-dir", "");
  if (!in.grasp_file.empty() && !in.grasp_dir.empty())
    throw UsageError("--grasp-file and --grasp-dir both give the grasps: give one");
  if (!in.grasp_dir.empty() && !fs::is_directory(in.grasp_dir))
    throw UsageError("--grasp-dir '" + in.grasp_dir + "' is not a folder");
  // Read now: a malformed file is bad input before any trial runs.
  if (!in.grasp_file.empty()) in.grasp_file_object = AddGraspFile(in.grasp_file, "", &in);
  if (!in.grasp_dir.empty())
    for (const std::string& f : GraspDirFiles(in.grasp_dir)) {
      AddGraspFile(f, fs::path(f).stem().string(), &in);
      in.grasp_dir_files.push_back(f);
    }
  return in;
}

void BenchInputs::SelectScene(const std::string& label, TrialOptions* o) const {
  if (IsSceneId(label)) {
    const long id = ParseInt(label, "scene id");  // too large: UsageError, like any malformed number
    if (id > (1L << 30)) throw UsageError("scene id " + label + " is out of range");
    o->scene = static_cast<int>(id);
    o->scene_file.clear();
    switchopt::ScenePath(o->scene);  // unknown id: std::invalid_argument
    return;
  }
  const auto it = scene_paths.find(label);
  if (it == scene_paths.end())
    throw UsageError("scene '" + label + "' is neither a shipped id nor the name of a --scene-file / --scene-files file");
  o->scene = kSceneFromFile;
  o->scene_file = it->second;
}

std::string BenchInputs::ScenePath(const std::string& label) const {
  TrialOptions o;
  SelectScene(label, &o);
  return TrialScenePath(o);
}

bool BenchInputs::HasGrasps(const std::string& object) const {
  if (!grasp_file.empty()) return object == grasp_file_object;
  if (!grasp_dir.empty()) return fs::is_regular_file(GraspFileFor(object));
  return true;
}

std::string BenchInputs::WhyNoGrasps(const std::string& object) const {
  if (!grasp_file.empty()) return "--grasp-file '" + grasp_file + "' holds " + grasp_file_object;
  return "no " + GraspFileFor(object);
}

std::string BenchInputs::GraspFileFor(const std::string& object) const {
  if (!grasp_file.empty()) return grasp_file;
  return grasp_dir.empty() ? "" : grasp_dir + "/" + object + ".json";
}

std::string BenchInputs::Identity() const {
  const auto hashed_name = [&](const std::string& path) { return " " + fs::path(path).filename().string() + " " + hashes.at(path); };
  std::string scenes, grasps;
  for (const auto& [label, path] : scene_paths) scenes += hashed_name(path);
  if (!grasp_file.empty()) grasps = hashed_name(grasp_file);
  for (const std::string& path : grasp_dir_files) grasps += hashed_name(path);
  std::string out;
  if (!scenes.empty()) out += "scene_files" + scenes;
  if (!grasps.empty()) out += (out.empty() ? "" : "; ") + std::string("grasp_files") + grasps;
  return out;
}

std::vector<std::pair<std::string, std::string>> BenchInputs::ForwardedFlags() const {
  std::vector<std::pair<std::string, std::string>> out;
  std::string files;
  for (const std::string& label : scenes)
    if (scene_paths.count(label)) files += (files.empty() ? "" : ",") + Absolute(scene_paths.at(label));
  if (!files.empty()) out.push_back({"scene-files", files});
  if (!grasp_file.empty()) out.push_back({"grasp-file", Absolute(grasp_file)});
  if (!grasp_dir.empty()) out.push_back({"grasp-dir", Absolute(grasp_dir)});
  return out;
}

bool IsSceneId(const std::string& label) {
  return !label.empty() && label.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace switchopt
