// `switchopt scenes`: the shipped scenes and their objects as JSON, checks one scene file, or writes
// SceneReplica-style layouts (--generate N --seed S --out DIR [--accept-graspable]).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "models/output_file.h"
#include "sim/world.h"
#include "tools/cli/commands.h"
#include "tools/cli/layout_acceptance.h"
#include "tools/cli/layout_generator.h"
#include "tools/cli/output_dir.h"

namespace switchopt {
namespace {

constexpr long kMaxLayouts = 1000;
constexpr long kMaxSeed = 1L << 62;

// Layout k of --generate N --seed S has seed S + k and lands in DIR/layout_<seed>.xml: `--generate 1 --seed
// S + k` writes the same file byte for byte.
int GenerateLayouts(long count, long seed, const std::string& dir, bool accept_graspable) {
  const ObjectLibrary lib = LoadObjectLibrary(DefaultObjectLibraryPath());
  const LayoutOptions options;
  const RobotDescription robot = LoadRobotDescription(DefaultUrdfPath());
  const std::string probe = (std::filesystem::path(dir) / ".layout_check.xml").string();
  LayoutAcceptance accept;
  if (accept_graspable)
    accept = [&](const Layout&, const std::string& mjcf) {
      WriteFileAtomically(probe, mjcf);  // World reads scene files from disk
      std::string why;
      try {
        why = WhyNotGraspable(robot, probe);
      } catch (...) {
        std::filesystem::remove(probe);
        throw;
      }
      std::filesystem::remove(probe);
      return why;
    };
  nlohmann::json out = nlohmann::json::array();
  for (long k = 0; k < count; ++k) {
    const uint64_t s = static_cast<uint64_t>(seed + k);
    std::vector<std::string> rejected;
    const Layout layout = GenerateLayout(lib, options, s, accept, &rejected);  // none passes: runtime_error, exit 1
    const std::string path = (std::filesystem::path(dir) / ("layout_" + std::to_string(s) + ".xml")).string();
    WriteFileAtomically(path, LayoutMjcf(lib, layout));
    nlohmann::json objects = nlohmann::json::array();
    for (const PlacedObject& p : layout.objects) objects.push_back(p.id);
    out.push_back({{"file", path}, {"seed", s}, {"draw", layout.draw}, {"rejected", rejected}, {"objects", objects}});
  }
  std::cout << out.dump() << "\n";
  return 0;
}

}  // namespace

// Lists every scene that loads; each one that does not is named on stderr (one line each) and makes the
// exit code 2, so one bad file neither hides the good scenes nor passes unnoticed.
// With --scene-file PATH: checks that one file (the user's own scene) and lists it, or names its first
// problem in one line (exit 2).
int RunScenes(Flags& flags) {
  const std::optional<std::string> file = flags.OptionalString("scene-file");
  const long generate = flags.Int("generate", 0, 1, kMaxLayouts);
  const long seed = flags.Int("seed", 1, 0, kMaxSeed);
  const std::optional<std::string> out_dir = flags.OptionalString("out");
  const bool accept_graspable = flags.Bool("accept-graspable");
  const bool generating = flags.given().count("generate") > 0;
  flags.Finish();
  if (!generating && (out_dir || accept_graspable || flags.given().count("seed")))
    throw UsageError("--out, --seed and --accept-graspable go with --generate N");
  if (generating) {
    if (file) throw UsageError("--generate writes new layouts: it takes no --scene-file");
    if (!out_dir) throw UsageError("--generate needs --out DIR (the folder for the layout files)");
    if (seed + generate - 1 > kMaxSeed) throw UsageError("--seed + --generate - 1 must be <= 2^62");
    PrepareOutputDir(*out_dir, "--out");  // empty, a file, not creatable or not writable: UsageError
    return GenerateLayouts(generate, seed, *out_dir, accept_graspable);
  }
  const RobotDescription robot = LoadRobotDescription(DefaultUrdfPath());
  if (file) {
    const World world(robot, *file);  // InputError: exit 2 with the one line
    std::cout << nlohmann::json::array({{{"file", world.scene_file_name()}, {"hash", world.scene_hash()},
                                         {"objects", world.object_names()}}}).dump()
              << "\n";
    return 0;
  }
  nlohmann::json out = nlohmann::json::array();
  int bad = 0;
  for (int id : AvailableScenes()) {
    try {
      World world(robot, ScenePath(id));
      out.push_back({{"id", id}, {"objects", world.object_names()}});
    } catch (const std::runtime_error& e) {  // InputError, or MuJoCo refusing the file
      std::fprintf(stderr, "switchopt scenes: error: skipped scene %d: %s\n", id, e.what());
      ++bad;
    }
  }
  std::cout << out.dump() << "\n";
  return bad ? 2 : 0;
}

}  // namespace switchopt
