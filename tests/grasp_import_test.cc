// import-grasps' conversions, checked by hand on small files of each format, and its refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "models/input_error.h"
#include "planner/grasp/grasp_import.h"
#include "models/pose_math.h"

namespace switchopt {
namespace {

constexpr double kTol = 1e-9;

ImportedGrasps Import(const std::string& text, FetchGraspFormat format) {
  return ImportFetchGrasps(text, "test.json", format, "035_power_drill");
}

// The message of the InputError `text` raises, "" if none.
std::string Refusal(const std::string& text, FetchGraspFormat format) {
  try {
    Import(text, format);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void ExpectPosition(const Pose& p, double x, double y, double z) {
  EXPECT_NEAR(p.position.x(), x, kTol);
  EXPECT_NEAR(p.position.y(), y, kTol);
  EXPECT_NEAR(p.position.z(), z, kTol);
}

// Grasp 0: identity rotation at (0.1, 0, 0.2): the grasping frame is 0.121 further along x.
// Grasp 1: wrist rotated +90 deg about z (qz = qw = sqrt(1/2), scalar-last) at (0, 0, 0.3): its x axis is
//          the object's +y, so the grasp sits at (0, 0.121, 0.3) with the same rotation.
// Grasp 2: approach straight down (Ry(+90 deg): x -> -z) at (0.05, 0.02, 0.4): grasp at (0.05, 0.02, 0.279).
//          Its dofs 0.05 + 0.05 = 0.10 m > 0.09: dropped.
const char* kSceneReplica = R"({"grasps": [
  {"pose": [0.1, 0.0, 0.2, 0, 0, 0, 1]},
  {"pose": [0.0, 0.0, 0.3, 0, 0, 0.70710678118654752, 0.70710678118654752], "dofs": [0.02, 0.02]},
  {"pose": [0.05, 0.02, 0.4, 0, 0.70710678118654752, 0, 0.70710678118654752], "dofs": [0.05, 0.05]},
  {"pose": [0.05, 0.02, 0.4, 0, 0.70710678118654752, 0, 0.70710678118654752], "dofs": [0.01, 0.015]}]})";

TEST(GraspImport, SceneReplicaPosesMoveAlongTheWristXAxisByThePadOffset) {
  const ImportedGrasps g = Import(kSceneReplica, FetchGraspFormat::kSceneReplica);
  EXPECT_EQ(g.read, 4);
  EXPECT_EQ(g.dropped_opening, 1);
  EXPECT_EQ(g.dropped_unsuccessful, 0);
  ASSERT_EQ(g.set.grasps.size(), 3u);
  EXPECT_EQ(g.set.object, "035_power_drill");
  ExpectPosition(g.set.grasps[0].T_object_grasp, 0.221, 0.0, 0.2);
  EXPECT_NEAR(g.set.grasps[0].opening_m, 0.09, kTol);  // no finger values: approached fully open
  ExpectPosition(g.set.grasps[1].T_object_grasp, 0.0, 0.121, 0.3);
  EXPECT_NEAR(AngleBetween(g.set.grasps[1].T_object_grasp.rotation,
                           Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))), 0.0, 1e-9);
  EXPECT_NEAR(g.set.grasps[1].opening_m, 0.04 + 0.006, kTol);  // the Fetch gap plus 3 mm per side
  ExpectPosition(g.set.grasps[2].T_object_grasp, 0.05, 0.02, 0.279);
  EXPECT_NEAR(g.set.grasps[2].opening_m, 0.025 + 0.006, kTol);
  // The approach (grasp x axis) of the top-down grasp points down the object's z.
  EXPECT_NEAR((g.set.grasps[2].T_object_grasp.rotation * Eigen::Vector3d::UnitX()).z(), -1.0, 1e-9);
}

// MGG: scalar-first quaternions; dofs in the Isaac convention (-0.025 open): gap = 0.05 - a - b; lateral
// shift (b - a) / 2 along the wrist's y.
// Grasp 0: identity at (0, 0, 0.25), dofs (-0.01, -0.01): gap 0.07, no shift -> (0.121, 0, 0.25), opening 0.076.
// Grasp 1: +90 deg about z (w = z = sqrt(1/2)) at (0.1, 0, 0), dofs (-0.02, 0.0): gap 0.07, shift +0.01 along
//          the wrist's y = the object's -x -> (0.1 - 0.01, 0.121, 0).
// Grasp 2: fall_time 0.4 s < 1 s: dropped as unsuccessful. Grasp 3: dofs (-0.025, -0.025): gap 0.10: dropped.
const char* kMgg = R"({"gripper": "fetch_gripper", "object_id": "035_power_drill",
  "pose": [[0, 0, 0.25, 1, 0, 0, 0], [0.1, 0, 0, 0.70710678118654752, 0, 0, 0.70710678118654752],
           [0, 0, 0.25, 1, 0, 0, 0], [0, 0, 0.25, 1, 0, 0, 0]],
  "dofs": [[-0.01, -0.01], [-0.02, 0.0], [-0.01, -0.01], [-0.025, -0.025]],
  "fall_time": [3.0, 3.0, 0.4, 3.0]})";

TEST(GraspImport, MggPosesAreScalarFirstAndRecentredOnAsymmetricFingers) {
  const ImportedGrasps g = Import(kMgg, FetchGraspFormat::kMgg);
  EXPECT_EQ(g.read, 4);
  EXPECT_EQ(g.dropped_unsuccessful, 1);
  EXPECT_EQ(g.dropped_opening, 1);
  ASSERT_EQ(g.set.grasps.size(), 2u);
  ExpectPosition(g.set.grasps[0].T_object_grasp, 0.121, 0.0, 0.25);
  EXPECT_NEAR(g.set.grasps[0].opening_m, 0.076, kTol);
  ExpectPosition(g.set.grasps[1].T_object_grasp, 0.09, 0.121, 0.0);
  EXPECT_NEAR(g.set.grasps[1].opening_m, 0.076, kTol);
  EXPECT_EQ(g.set.grasps[1].index, 1);
}

TEST(GraspImport, MalformedFilesAreOneLineNamingTheField) {
  const FetchGraspFormat sr = FetchGraspFormat::kSceneReplica, mgg = FetchGraspFormat::kMgg;
  const std::vector<std::tuple<std::string, FetchGraspFormat, std::string>> cases = {
      {"{\"grasps\": [", sr, "not valid JSON"},
      {"[1, 2]", sr, "must be a JSON object"},
      {"{}", sr, "grasps: missing"},
      {"{\"grasps\": [{\"pose\": [0, 0, 0, 0, 0, 0]}]}", sr, "grasps[0].pose: must be an array of 7"},
      {"{\"grasps\": [{\"pose\": [0, 0, 0, 0, 0, 0, 2]}]}", sr, "grasps[0].pose: quaternion norm"},
      {"{\"grasps\": [{\"pose\": [0, \"x\", 0, 0, 0, 0, 1]}]}", sr, "grasps[0].pose: must hold finite numbers"},
      {"{\"grasps\": [{\"pose\": [0, 0, 0, 0, 0, 0, 1], \"dofs\": [-0.01, 0]}]}", sr, "grasps[0].dofs"},
      {"{\"grasps\": [{\"pose\": [0, 0, 0, 0, 0, 0, 1], \"dofs\": [0.05, 0.05]}]}", sr, "no grasp left to convert"},
      {"{\"grasps\": [3]}", sr, "grasps[0]: must be an object"},
      {"{\"gripper\": \"franka_panda\", \"pose\": []}", mgg, "gripper: only \"fetch_gripper\""},
      {"{\"gripper\": \"fetch_gripper\", \"pose\": [[0, 0, 0, 1, 0, 0, 0]], \"dofs\": []}", mgg, "dofs: has 0 entries for 1 poses"},
      {"{\"gripper\": \"fetch_gripper\", \"pose\": [[0, 0, 0, 1, 0, 0, 0]], \"result\": [\"ok\"]}", mgg, "result[0]"},
      {"{\"gripper\": \"fetch_gripper\"}", mgg, "pose: missing"},
  };
  for (const auto& [text, format, needle] : cases) {
    const std::string why = Refusal(text, format);
    EXPECT_NE(why.find("grasp file 'test.json'"), std::string::npos) << text << ": " << why;
    EXPECT_NE(why.find(needle), std::string::npos) << text << ": " << why;
    EXPECT_EQ(why.find('\n'), std::string::npos) << why;
  }
  EXPECT_THROW(ParseFetchGraspFormat("graspit"), std::invalid_argument);
}

}  // namespace
}  // namespace switchopt
