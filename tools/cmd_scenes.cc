// `switchopt scenes`: the shipped scenes and their objects as JSON.
#include <nlohmann/json.hpp>

#include <iostream>

#include "sim/world.h"
#include "tools/commands.h"

namespace switchopt {

int RunScenes(Flags& flags) {
  flags.Finish();
  const RobotDescription robot = LoadRobotDescription(DefaultUrdfPath());
  nlohmann::json out = nlohmann::json::array();
  for (int id : AvailableScenes()) {
    World world(robot, ScenePath(id));
    out.push_back({{"id", id}, {"objects", world.object_names()}});
  }
  std::cout << out.dump() << "\n";
  return 0;
}

}  // namespace switchopt
