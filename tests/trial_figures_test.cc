// Trial figures (render/trial_figures.h) of scene 10: the filmstrip has the requested size, is not
// blank, and shows the table and the robot where the camera model projects them; the plan image draws
// both paths and the grasp markers; same input, same PNG bytes; errors are one-line exceptions.
#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <unistd.h>

#include "render/trial_figures.h"
#include "sim/kinematics.h"
#include "tests/grasp_fixture.h"

namespace switchopt::render {
namespace {

constexpr int kW = 320, kH = 240, kGap = 4;

std::string TempPng(const std::string& name) {
  return "/tmp/switchopt_figures_" + std::to_string(getpid()) + "_" + name + ".png";
}

Image ReadPng(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  Image img;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    ADD_FAILURE() << "cannot read " << path;
    return img;
  }
  png.format = PNG_FORMAT_RGB;
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  img.rgb.resize(PNG_IMAGE_SIZE(png));
  png_image_finish_read(&png, nullptr, img.rgb.data(), 0, nullptr);
  return img;
}

std::vector<char> Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

// Right arm raised, gripper pointing down over the middle of the table (clear of the objects).
JointVector HandOverTable(const World& world) {
  const Eigen::Matrix3d down = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return testing::SolveIk(world, {0.6, -0.12, 1.0}, down, testing::Via());
}

// A synthetic execution: the start pose, then the hand over the table.
ExecutionResult TwoFrames(const World& world) {
  ExecutionResult r;
  std::vector<double> moved = world.start_qpos();
  const JointVector q = HandOverTable(world);
  for (int i = 0; i < kDof; ++i) moved[world.planned_qpos()[i]] = q[i];
  r.frames = {{0.0, world.start_qpos(), "approach"}, {1.5, moved, "lift"}};
  return r;
}

PixelCoord Where(const World& world, const CameraPose& cam, const Eigen::Vector3d& p) {
  const double xyz[3] = {p.x(), p.y(), p.z()};
  return ProjectToPixel(cam, world.model()->vis.global.fovy, kW, kH, xyz);
}

const uint8_t* PixelAt(const Image& img, const PixelCoord& px, int frame) {
  return img.Pixel(static_cast<int>(px.x_px) + frame * (kW + kGap), static_cast<int>(px.y_px));
}

std::string Rgb(const uint8_t* p) {
  return "(" + std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]) + ")";
}

class TrialFiguresTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { world_ = World::Load(10).release(); }
  static void TearDownTestSuite() { delete world_; }
  void TearDown() override {
    for (const std::string& f : files_) std::remove(f.c_str());
  }
  std::string File(const std::string& name) {
    files_.push_back(TempPng(name));
    return files_.back();
  }
  static FilmstripOptions Small() {
    FilmstripOptions o;
    o.width = kW;
    o.height = kH;
    o.gap_px = kGap;
    return o;
  }
  static World* world_;
  std::vector<std::string> files_;
};
World* TrialFiguresTest::world_ = nullptr;

TEST_F(TrialFiguresTest, FilmstripShowsTableAndRobotWhereTheCameraSaysSo) {
  const std::string path = File("strip");
  WriteFilmstrip(*world_, TwoFrames(*world_), path, Small());
  const Image img = ReadPng(path);
  ASSERT_EQ(img.width, 2 * kW + kGap);
  ASSERT_EQ(img.height, kH);

  // Not blank: many distinct colours in the first snapshot.
  int non_background = 0;
  const uint8_t* corner = img.Pixel(0, kH - 1);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (std::abs(img.Pixel(x, y)[0] - corner[0]) + std::abs(img.Pixel(x, y)[1] - corner[1]) > 30) ++non_background;
  EXPECT_GT(non_background, kW * kH / 5);

  const CameraPose cam = Small().camera;
  // Table top, in a free spot between the objects: table brown (0.55, 0.38, 0.22) under any lighting.
  const PixelCoord table = Where(*world_, cam, {0.98, -0.2, 0.75});
  ASSERT_TRUE(table.in_image);
  for (int frame = 0; frame < 2; ++frame) {
    const uint8_t* p = PixelAt(img, table, frame);
    EXPECT_TRUE(p[0] > p[1] && p[1] > p[2] && p[0] > 1.5 * p[2]) << "table pixel " << Rgb(p);
  }
  // Robot: the palm (dark grey 0.25, 0.25, 0.28) where FK puts it in frame 1; in frame 0 the same
  // pixel shows what is behind (table or floor), since the arm is still folded at the robot's side.
  Kinematics kin(*world_);
  kin.SetConfiguration(HandOverTable(*world_));
  const int palm = mj_name2id(world_->model(), mjOBJ_GEOM, "gripper_right_palm_low_capsule");
  ASSERT_GE(palm, 0);
  const PixelCoord hand = Where(*world_, cam, Eigen::Map<const Eigen::Vector3d>(kin.data()->geom_xpos + 3 * palm));
  ASSERT_TRUE(hand.in_image);
  const uint8_t* with = PixelAt(img, hand, 1);
  const uint8_t* without = PixelAt(img, hand, 0);
  EXPECT_LT(std::max({with[0], with[1], with[2]}) - std::min({with[0], with[1], with[2]}), 25) << Rgb(with);
  EXPECT_LT(with[0], 110) << "palm pixel " << Rgb(with);
  EXPECT_GT(std::abs(with[0] - without[0]) + std::abs(with[1] - without[1]) + std::abs(with[2] - without[2]), 60)
      << Rgb(with) << " vs " << Rgb(without);
}

TEST_F(TrialFiguresTest, SameInputSamePngBytes) {
  const std::string a = File("a"), b = File("b");
  WriteFilmstrip(*world_, TwoFrames(*world_), a, Small());
  WriteFilmstrip(*world_, TwoFrames(*world_), b, Small());
  const std::vector<char> bytes = Bytes(a);
  EXPECT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes, Bytes(b));
}

TEST_F(TrialFiguresTest, FilmstripPicksEvenlySpacedFrames) {
  ExecutionResult r;
  for (int k = 0; k < 11; ++k) r.frames.push_back({0.1 * k, world_->start_qpos(), "hold"});
  FilmstripOptions o = Small();
  o.frames = 3;
  const std::string path = File("three");
  WriteFilmstrip(*world_, r, path, o);
  EXPECT_EQ(ReadPng(path).width, 3 * kW + 2 * kGap);
}

struct ColourCounts {
  int pink = 0, green = 0, orange = 0;
};

ColourCounts CountPlanColours(const Image& img) {
  ColourCounts n;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.Pixel(x, y);
      if (p[0] > 180 && p[2] > 110 && p[1] + 50 < p[0] && p[2] > p[1] + 20) ++n.pink;
      if (p[1] > 150 && p[0] < 100 && p[2] < 100) ++n.green;
      if (p[0] > 180 && p[1] > 70 && p[1] + 50 < p[0] && p[2] < 60) ++n.orange;
    }
  return n;
}

TEST_F(TrialFiguresTest, PlanImageDrawsBothPathsAndGrasps) {
  Eigen::Vector3d grasp;
  const std::vector<JointVector> plan = testing::CanPlan(*world_, &grasp);
  std::vector<JointVector> initial = plan;
  initial[1][1] -= 0.3;  // a different standoff: the pink path bends elsewhere
  PlanImageOptions o;
  o.width = kW * 2;
  o.height = kH * 2;
  o.grasp_marker_radius_m = 0.015;
  const std::string path = File("plan"), bare = File("bare");
  WritePlanImage(*world_, initial, plan, {grasp, grasp + Eigen::Vector3d(0, 0.05, 0)}, path, o);
  WritePlanImage(*world_, {}, {}, {}, bare, o);  // negative control: the scene's own colours
  const Image img = ReadPng(path);
  ASSERT_EQ(img.width, o.width);
  ASSERT_EQ(img.height, o.height);
  const ColourCounts with = CountPlanColours(img), without = CountPlanColours(ReadPng(bare));
  std::printf("pink %d/%d green %d/%d orange %d/%d\n", with.pink, without.pink, with.green, without.green,
              with.orange, without.orange);
  EXPECT_GT(with.pink, without.pink + 30);
  EXPECT_GT(with.green, without.green + 30);
  EXPECT_GT(with.orange, without.orange + 5);
}

TEST_F(TrialFiguresTest, ErrorsAreOneLineExceptions) {
  EXPECT_THROW(WriteFilmstrip(*world_, ExecutionResult{}, File("empty"), Small()), std::invalid_argument);
  FilmstripOptions bad = Small();
  bad.frames = 0;
  EXPECT_THROW(WriteFilmstrip(*world_, TwoFrames(*world_), File("bad"), bad), std::invalid_argument);
  try {
    WriteFilmstrip(*world_, TwoFrames(*world_), "/nonexistent_dir/x.png", Small());
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("WriteFilmstrip: ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace switchopt::render
