// `switchopt grasps`: the grasp candidates of one scene object as a grasp-set JSON file (planner/grasp_io.h).
#include <filesystem>
#include <iostream>
#include <limits>

#include "planner/grasp_generator.h"
#include "planner/grasp_io.h"
#include "tools/commands.h"
#include "tools/output_dir.h"

namespace switchopt {

int RunGrasps(Flags& flags) {
  const std::optional<std::string> scene = flags.OptionalString("scene");
  const std::optional<std::string> object = flags.OptionalString("object");
  GraspGeneratorOptions options;
  options.count = static_cast<int>(flags.Int("count", options.count, 1, 100000));
  options.seed = static_cast<uint64_t>(flags.Int("seed", 0, 0, std::numeric_limits<long>::max()));
  const std::optional<std::string> out = flags.OptionalString("out");
  flags.Finish();
  if (!scene) throw UsageError("--scene is required");
  if (!object) throw UsageError("--object is required");
  if (out) {  // before generating: a bad --out is bad input, not a failure after the work
    if (out->empty() || std::filesystem::is_directory(*out)) throw UsageError("--out '" + *out + "' must name a file");
    const std::string parent = std::filesystem::path(*out).parent_path().string();
    CheckOutputDirUsable(parent.empty() ? "." : parent, "--out");
  }
  const long scene_id = ParseInt(*scene, "--scene");
  if (scene_id < 0 || scene_id > std::numeric_limits<int>::max()) throw UsageError("--scene must be a scene id");
  const auto world = World::Load(static_cast<int>(scene_id));  // unknown scene: std::invalid_argument
  const GraspSet set = GenerateGrasps(*world, *object, options);  // unknown object: std::invalid_argument
  if (out) {
    WriteGraspSet(*out, set);
    std::cerr << "wrote " << set.grasps.size() << " grasps of " << set.object << " to " << *out << "\n";
  } else {
    std::cout << GraspSetToJson(set) << "\n";
  }
  return 0;
}

}  // namespace switchopt
