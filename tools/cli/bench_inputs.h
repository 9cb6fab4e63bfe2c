// BenchInputs: the scene and grasp files a bench runs on, besides the shipped scenes.
//
//   --scenes 10,25,...          shipped scenes by id (the default: all five, unless scene files are given)
//   --scene-file PATH           one scene file; --scene-files A,B,... or --scene-files DIR (every *.xml in it)
//   --grasp-file PATH           one grasp set: its object's trials plan toward it
//   --grasp-dir DIR             DIR/<object>.json per object; objects without a file are left out of
//                               `--objects all` (and refused when named)
// A scene file is named by its file name (no folder) in keys, results and the report, so names must be
// unique, not all digits (those are shipped ids) and without whitespace. The files' names and content
// hashes are the folder's input identity (ExperimentId::inputs): a folder never mixes results of other
// scene or grasp files.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "planner/trial_data/trial_options.h"
#include "tools/cli/flags.h"

namespace switchopt {

// Whether a scene label is a shipped SceneReplica id (all digits), not a scene file's name.
bool IsSceneId(const std::string& label);

struct BenchInputs {
  std::vector<std::string> scenes;                 // labels in grid order: shipped ids, then scene files
  std::map<std::string, std::string> scene_paths;  // scene-file label -> path as given
  std::string grasp_file, grasp_dir;               // as given ("" = not used)
  std::string grasp_file_object;                   // the object of grasp_file
  // Input file path -> ContentHash of the bytes that were validated (read once, hashed as read).
  std::map<std::string, std::string> hashes;
  std::vector<std::string> grasp_dir_files;  // the DIR/*.json of --grasp-dir, sorted

  // Sets options->scene / scene_file for the scene `label`; UsageError for a label this bench does not have.
  void SelectScene(const std::string& label, TrialOptions* options) const;
  // The scene file of `label` (shipped or not).
  std::string ScenePath(const std::string& label) const;
  // Whether the grasp files give `object` its grasps (always true without grasp files: they are generated).
  bool HasGrasps(const std::string& object) const;
  // Why HasGrasps(object) is false, for messages.
  std::string WhyNoGrasps(const std::string& object) const;
  // The grasp file of `object`'s trials, "" when generated.
  std::string GraspFileFor(const std::string& object) const;
  // "scene_files a.xml fnv1a64:.. b.xml ..; grasp_files x.json fnv1a64:.." ("" without files).
  std::string Identity() const;
  // The input flags (name, value) with absolute paths, for the self-contained commands of --list.
  std::vector<std::pair<std::string, std::string>> ForwardedFlags() const;
};

// Reads the flags above. With `one` (bench --one) --scenes is not read (the key names the scene).
// Every grasp file (--grasp-file, each DIR/*.json of --grasp-dir) is read once, parsed and checked here
// (its object is the file's name in a --grasp-dir, it holds grasps): InputError (exit 2) before any
// trial runs, never a recorded "error" trial. File names must be UTF-8 (they are recorded in JSON).
// Scene files are read and hashed here and checked when they load, also before any trial.
BenchInputs ReadBenchInputs(Flags& flags, bool one);

}  // namespace switchopt
