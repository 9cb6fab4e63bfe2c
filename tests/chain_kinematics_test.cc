// ChainKinematics (the grasp frame through the root-to-frame chain model) against Kinematics on the full
// World model: same pose and Jacobian at random configurations, far fewer bodies.
#include <gtest/gtest.h>

#include <random>

#include "sim/chain_kinematics.h"
#include "sim/mjcf_builder.h"
#include "tests/test_scene.h"

namespace switchopt {
namespace {

TEST(ChainKinematics, MatchesTheFullModel) {
  World world(LoadRobotDescription(DefaultUrdfPath()), testing::WriteTestScene("chain", ""));
  Kinematics full(world);
  ChainKinematics chain(world);
  const int site = world.FrameSite(RightArm().grasp_frame);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int sample = 0; sample < 200; ++sample) {
    JointVector q;
    for (int k = 0; k < kDof; ++k)
      q[k] = world.lower_limits()[k] + u(rng) * (world.upper_limits()[k] - world.lower_limits()[k]);
    full.SetConfiguration(q);
    chain.SetConfiguration(q);
    const Pose a = full.FramePose(site), b = chain.FramePose();
    EXPECT_LT((a.position - b.position).norm(), 1e-12) << "sample " << sample;
    EXPECT_LT(a.rotation.angularDistance(b.rotation), 1e-12) << "sample " << sample;
    const FrameJacobian Ja = full.Jacobian(site), Jb = chain.Jacobian();
    EXPECT_LT((Ja - Jb).cwiseAbs().maxCoeff(), 1e-12) << "sample " << sample;
  }
  // The finger joints are off the chain: their columns are zero (they do not move the grasping frame).
  EXPECT_EQ(chain.Jacobian().rightCols<kDof - kArmDof>().cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT(world.grasp_chain_model()->nbody, world.model()->nbody / 2);
  EXPECT_EQ(world.grasp_chain_model()->ngeom, 0);
}

TEST(ChainKinematics, UnknownTipLinkIsAnInvalidArgument) {
  const RobotDescription robot = LoadRobotDescription(DefaultUrdfPath());
  EXPECT_THROW(BuildFrameChainMjcf(robot, "no_such_link"), std::invalid_argument);
  const std::string chain = BuildFrameChainMjcf(robot, RightArm().grasp_frame);
  EXPECT_NE(chain.find("arm_right_7_link"), std::string::npos);
  EXPECT_EQ(chain.find("arm_left_1_link"), std::string::npos);
  EXPECT_EQ(chain.find("<geom"), std::string::npos);
}

}  // namespace
}  // namespace switchopt
