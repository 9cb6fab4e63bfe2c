// `switchopt fk`: the pose of one robot frame in the world frame as JSON.
#include <nlohmann/json.hpp>

#include <iostream>

#include "sim/kinematics.h"
#include "tools/cli/commands.h"

namespace switchopt {

int RunFk(Flags& flags) {
  const std::vector<double> joints = flags.DoubleList("joints");
  const Arm arm = ParseArm(flags.String("arm", "right"));
  const std::string frame = flags.String("frame", PlanningGroupFor(arm).grasp_frame);
  const long scene = flags.Int("scene", 10, 0, 1 << 30);
  flags.Finish();
  if (joints.size() != kArmDof)
    throw UsageError("--joints needs " + std::to_string(kArmDof) + " comma-separated values (torso, --arm's joints 1-7), got " +
                     std::to_string(joints.size()));
  auto world = World::Load(static_cast<int>(scene), arm);
  JointVector q = world->start_configuration();
  for (int i = 0; i < kArmDof; ++i) {
    q[i] = joints[i];
    if (q[i] < world->lower_limits()[i] || q[i] > world->upper_limits()[i])
      throw UsageError("--joints: " + world->group().joint_names[i] + " = " + std::to_string(q[i]) + " is outside [" +
                       std::to_string(world->lower_limits()[i]) + ", " + std::to_string(world->upper_limits()[i]) + "]");
  }
  Kinematics kin(*world);
  kin.SetConfiguration(q);
  const Pose T = kin.FramePose(world->FrameSite(frame));
  nlohmann::json out = {{"frame", frame},
                        {"position", {T.position.x(), T.position.y(), T.position.z()}},
                        {"quaternion_wxyz", {T.rotation.w(), T.rotation.x(), T.rotation.y(), T.rotation.z()}}};
  std::cout << out.dump() << "\n";
  return 0;
}

}  // namespace switchopt
