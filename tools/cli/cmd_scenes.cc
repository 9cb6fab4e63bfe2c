// `switchopt scenes`: the shipped scenes and their objects as JSON, or checks one scene file.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

#include "sim/world.h"
#include "tools/cli/commands.h"

namespace switchopt {

// Lists every scene that loads; each one that does not is named on stderr (one line each) and makes the
// exit code 2, so one bad file neither hides the good scenes nor passes unnoticed.
// With --scene-file PATH: checks that one file (the user's own scene) and lists it, or names its first
// problem in one line (exit 2).
int RunScenes(Flags& flags) {
  const std::optional<std::string> file = flags.OptionalString("scene-file");
  flags.Finish();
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
