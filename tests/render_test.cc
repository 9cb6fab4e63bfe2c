// Headless tests of render/: PNG writing, OSMesa rendering of a small scene, the free-camera
// projection, overlays and filmstrips. Every colour check uses pixels located through
// SceneRenderer::Project, so a wrong projection formula, a missing row flip or a blank render fails.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <png.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/filmstrip.h"
#include "render/image.h"
#include "render/osmesa_context.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"

namespace switchopt::render {
namespace {

// Floor (grey), a blue table-like box at x = 0.8 with its top at z = 0.75, a red capsule standing
// at the origin (centre at z = 0.35) and a directional light from above.
constexpr char kSceneXml[] = R"(
<mujoco model="render_test">
  <visual><global offwidth="320" offheight="240"/></visual>
  <worldbody>
    <light directional="true" pos="0 0 3" dir="0 0 -1" castshadow="false"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.5 0.5 0.5 1"/>
    <geom name="table" type="box" pos="0.8 0 0.375" size="0.25 0.3 0.375" rgba="0.15 0.25 0.85 1"/>
    <body name="capsule" pos="0 0 0">
      <geom name="capsule" type="capsule" fromto="0 0 0.06 0 0 0.64" size="0.06" rgba="0.9 0.1 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
)";

constexpr int kWidth = 320;
constexpr int kHeight = 240;

void ThrowingMjError(const char* msg) { throw std::runtime_error(std::string("MuJoCo error: ") + msg); }
void PrintMjWarning(const char* msg) { std::fprintf(stderr, "MuJoCo warning: %s\n", msg); }

mjModel* LoadFromString(const char* xml) {
  std::unique_ptr<mjVFS> vfs(new mjVFS);  // several MB: never on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "render_test.xml";
  const int len = static_cast<int>(std::strlen(xml));
  if (mj_makeEmptyFileVFS(vfs.get(), name, len) != 0) return nullptr;
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml, len);
  char err[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  if (!m) ADD_FAILURE() << "mj_loadXML: " << err;
  return m;
}

// Index of the channel that clearly dominates (> 1.5x each other channel and > 60), else -1.
int DominantChannel(const uint8_t* p) {
  for (int c = 0; c < 3; ++c) {
    const int o1 = p[(c + 1) % 3], o2 = p[(c + 2) % 3];
    if (p[c] > 60 && p[c] > 1.5 * o1 && p[c] > 1.5 * o2) return c;
  }
  return -1;
}
constexpr int kRed = 0, kGreen = 1, kBlue = 2;

std::string PixelString(const uint8_t* p) {
  return "(" + std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]) + ")";
}

std::vector<char> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "switchopt_render_test_" + name;
}

class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Before any other MuJoCo call: the default handler waits on stdin.
    mju_user_error = ThrowingMjError;
    mju_user_warning = PrintMjWarning;
    model_ = LoadFromString(kSceneXml);
    ASSERT_NE(model_, nullptr);
    data_ = mj_makeData(model_);
    mj_forward(model_, data_);
    renderer_ = new SceneRenderer(model_, kWidth, kHeight);  // shared: context setup ~0.3-0.5 s
  }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  void SetUp() override { ASSERT_NE(renderer_, nullptr); }

  // Looking along +y from the -y side, slightly down: world +x is to the right, the capsule left
  // of centre, the table right of it, open background above the floor's far edge.
  static CameraPose Camera() {
    CameraPose cam;
    cam.lookat[0] = 0.4;
    cam.lookat[1] = 0.0;
    cam.lookat[2] = 0.45;
    cam.distance_m = 2.6;
    cam.azimuth_deg = 90.0;
    cam.elevation_deg = -20.0;
    return cam;
  }

  static PixelCoord ProjectOrFail(const Vec3& p) {
    const double pw[3] = {p[0], p[1], p[2]};
    PixelCoord px = renderer_->Project(Camera(), pw);
    EXPECT_TRUE(px.in_image) << "point (" << p[0] << "," << p[1] << "," << p[2] << ") projects to ("
                             << px.x_px << "," << px.y_px << ")";
    return px;
  }
  static const uint8_t* PixelAt(const Image& img, const PixelCoord& px) {
    return img.Pixel(static_cast<int>(px.x_px), static_cast<int>(px.y_px));
  }

  static mjModel* model_;
  static mjData* data_;
  static SceneRenderer* renderer_;
};
mjModel* RenderTest::model_ = nullptr;
mjData* RenderTest::data_ = nullptr;
SceneRenderer* RenderTest::renderer_ = nullptr;

TEST_F(RenderTest, ImageHasRequestedSizeAndIsNotBlank) {
  const Image img = renderer_->Render(data_, Camera());
  ASSERT_EQ(img.width, kWidth);
  ASSERT_EQ(img.height, kHeight);
  ASSERT_EQ(img.rgb.size(), static_cast<size_t>(kWidth) * kHeight * 3);
  const uint8_t* corner = img.Pixel(0, 0);
  int differing = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (std::memcmp(img.Pixel(x, y), corner, 3) != 0) ++differing;
    }
  }
  EXPECT_GT(differing, kWidth * kHeight / 4) << "corner colour " << PixelString(corner);
  EXPECT_EQ(renderer_->last_dropped_geoms(), 0);
}

TEST_F(RenderTest, ObjectsAppearAtTheirProjectedPixels) {
  const Image img = renderer_->Render(data_, Camera());
  WritePng(TempPath("scene.png"), img);  // for inspection when this fails

  const PixelCoord table_top = ProjectOrFail({0.8, 0.0, 0.75});
  EXPECT_EQ(DominantChannel(PixelAt(img, table_top)), kBlue)
      << "table top at (" << table_top.x_px << "," << table_top.y_px << ") is " << PixelString(PixelAt(img, table_top));

  const PixelCoord capsule = ProjectOrFail({0.0, 0.0, 0.35});
  EXPECT_EQ(DominantChannel(PixelAt(img, capsule)), kRed)
      << "capsule at (" << capsule.x_px << "," << capsule.y_px << ") is " << PixelString(PixelAt(img, capsule));

  // Far beyond the floor's edge (y = 3), at camera height: open background.
  const CameraFrame frame = FreeCameraFrame(Camera());
  const PixelCoord sky = ProjectOrFail({0.4, 30.0, frame.position[2]});
  EXPECT_LT(sky.y_px, 0.25 * kHeight);  // in the upper part of the image, as it must be
  const int dominant = DominantChannel(PixelAt(img, sky));
  EXPECT_NE(dominant, kRed) << PixelString(PixelAt(img, sky));
  EXPECT_NE(dominant, kBlue) << PixelString(PixelAt(img, sky));
  EXPECT_EQ(std::memcmp(PixelAt(img, sky), img.Pixel(0, 0), 3), 0)
      << "sky " << PixelString(PixelAt(img, sky)) << " vs corner " << PixelString(img.Pixel(0, 0));

  // The floor just in front of the capsule is grey (no dominant channel), and the capsule is left
  // of the table in the image (+x to the right for azimuth 90).
  const PixelCoord floor = ProjectOrFail({0.0, -0.5, 0.0});
  EXPECT_EQ(DominantChannel(PixelAt(img, floor)), -1) << PixelString(PixelAt(img, floor));
  EXPECT_LT(capsule.x_px, table_top.x_px);
}

TEST_F(RenderTest, ProjectionMatchesMujocoCamera) {
  renderer_->Render(data_, Camera());
  const mjvScene& scn = renderer_->scene();
  const CameraFrame frame = FreeCameraFrame(Camera());
  for (int i = 0; i < 3; ++i) {
    // mjr_render uses the average of the two (stereo) eye cameras.
    const double pos = 0.5 * (scn.camera[0].pos[i] + scn.camera[1].pos[i]);
    EXPECT_NEAR(pos, frame.position[i], 1e-5) << i;
    EXPECT_NEAR(scn.camera[0].forward[i], frame.forward[i], 1e-5) << i;
    EXPECT_NEAR(scn.camera[0].up[i], frame.up[i], 1e-5) << i;
  }
  const double kPi = 3.14159265358979323846;
  const mjvGLCamera& gl = scn.camera[0];
  EXPECT_NEAR(gl.frustum_center, 0.0, 1e-6);
  EXPECT_NEAR(gl.frustum_top, -gl.frustum_bottom, 1e-6);
  EXPECT_NEAR(gl.frustum_top / gl.frustum_near, std::tan(0.5 * model_->vis.global.fovy * kPi / 180.0), 1e-5);

  // The look-at point is the image centre; a point behind the camera is not in front.
  const CameraPose cam = Camera();
  const PixelCoord centre = renderer_->Project(cam, cam.lookat);
  EXPECT_NEAR(centre.x_px, kWidth / 2.0, 1e-9);
  EXPECT_NEAR(centre.y_px, kHeight / 2.0, 1e-9);
  EXPECT_NEAR(centre.depth_m, cam.distance_m, 1e-9);
  const double behind[3] = {frame.position[0] - frame.forward[0], frame.position[1] - frame.forward[1],
                            frame.position[2] - frame.forward[2]};
  EXPECT_FALSE(renderer_->Project(cam, behind).in_front);
}

TEST_F(RenderTest, SphereMarkerAppearsAtProjectedPixel) {
  // Markers in open floor/background areas, away from the objects, at several image positions.
  const std::vector<Vec3> points = {{-0.6, -0.4, 0.2}, {0.4, 0.8, 1.2}, {1.3, -0.6, 0.05}};
  std::vector<Overlay> extras;
  for (const Vec3& p : points) extras.push_back(SphereMarker{p, 0.03, {0.1f, 0.9f, 0.1f, 1.0f}});
  const Image img = renderer_->Render(data_, Camera(), extras);
  WritePng(TempPath("spheres.png"), img);
  for (const Vec3& p : points) {
    const PixelCoord px = ProjectOrFail(p);
    EXPECT_EQ(DominantChannel(PixelAt(img, px)), kGreen)
        << "marker at (" << px.x_px << "," << px.y_px << ") is " << PixelString(PixelAt(img, px));
  }
}

TEST_F(RenderTest, SameInputGivesIdenticalPngBytes) {
  const std::vector<Overlay> extras = {LineStrip{{{-0.5, -0.5, 0.1}, {0.5, -0.5, 0.9}}, {1, 1, 0, 1}, 2.0},
                                       SphereMarker{{0.3, -0.3, 0.3}, 0.04, {0, 1, 0, 1}}};
  const std::string a = TempPath("same_a.png"), b = TempPath("same_b.png");
  WritePng(a, renderer_->Render(data_, Camera(), extras, "frame 1"));
  WritePng(b, renderer_->Render(data_, Camera(), extras, "frame 1"));
  const std::vector<char> bytes_a = ReadFile(a), bytes_b = ReadFile(b);
  ASSERT_GT(bytes_a.size(), 100u);
  EXPECT_TRUE(bytes_a == bytes_b) << a << " and " << b << " differ";
  // And a different camera gives different bytes (the comparison above is not vacuous).
  CameraPose other = Camera();
  other.azimuth_deg += 10.0;
  WritePng(b, renderer_->Render(data_, other, extras, "frame 1"));
  EXPECT_FALSE(bytes_a == ReadFile(b));
}

TEST_F(RenderTest, LineStripChangesPixelsAlongItsPath) {
  const Image plain = renderer_->Render(data_, Camera());
  // A polyline in front of the objects (y = -0.7), zig-zagging across the image.
  const LineStrip line{{{-0.6, -0.7, 0.3}, {0.0, -0.7, 0.9}, {0.8, -0.7, 0.3}, {1.4, -0.7, 0.8}},
                       {1.0f, 0.0f, 1.0f, 1.0f}, 3.0};
  const Image with_line = renderer_->Render(data_, Camera(), {line});
  WritePng(TempPath("line.png"), with_line);

  auto changed_near = [&](double x, double y) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int xi = static_cast<int>(x) + dx, yi = static_cast<int>(y) + dy;
        if (xi < 0 || yi < 0 || xi >= kWidth || yi >= kHeight) continue;
        if (std::memcmp(plain.Pixel(xi, yi), with_line.Pixel(xi, yi), 3) != 0) return true;
      }
    }
    return false;
  };
  for (size_t i = 1; i < line.points_m.size(); ++i) {
    const PixelCoord a = ProjectOrFail(line.points_m[i - 1]);
    const PixelCoord b = ProjectOrFail(line.points_m[i]);
    for (double t : {0.1, 0.3, 0.5, 0.7, 0.9}) {
      // The projection of a straight 3-D segment is a straight 2-D segment.
      const double x = a.x_px + t * (b.x_px - a.x_px), y = a.y_px + t * (b.y_px - a.y_px);
      EXPECT_TRUE(changed_near(x, y)) << "segment " << i << " t=" << t << " pixel (" << x << "," << y << ")";
    }
  }
  // Far from the path (the bottom-left corner region, floor) nothing changes.
  EXPECT_EQ(std::memcmp(plain.Pixel(5, kHeight - 5), with_line.Pixel(5, kHeight - 5), 3), 0);
}

TEST_F(RenderTest, LabelChangesTopLeftCorner) {
  const Image plain = renderer_->Render(data_, Camera());
  const Image labelled = renderer_->Render(data_, Camera(), {}, "t = 1.25 s");
  int changed_top_left = 0, changed_bottom_right = 0;
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 120; ++x) {
      changed_top_left += std::memcmp(plain.Pixel(x, y), labelled.Pixel(x, y), 3) != 0;
      changed_bottom_right += std::memcmp(plain.Pixel(kWidth - 1 - x, kHeight - 1 - y),
                                          labelled.Pixel(kWidth - 1 - x, kHeight - 1 - y), 3) != 0;
    }
  }
  EXPECT_GT(changed_top_left, 50);
  EXPECT_EQ(changed_bottom_right, 0);
}

TEST_F(RenderTest, OverlaysBeyondMaxGeomsAreDroppedAndCounted) {
  SceneRendererOptions options;
  options.max_geoms = model_->ngeom + 2;  // room for two overlay geoms only
  SceneRenderer small(model_, 64, 48, options);
  LineStrip line;
  for (int i = 0; i < 6; ++i) line.points_m.push_back({0.1 * i, 0.0, 0.5});  // 5 segments
  small.Render(data_, Camera(), {line});
  EXPECT_EQ(small.last_dropped_geoms(), 3);
  EXPECT_EQ(small.scene().ngeom, small.scene().maxgeom);
  // The shared renderer still works after another context was current.
  EXPECT_EQ(renderer_->Render(data_, Camera()).width, kWidth);
}

TEST_F(RenderTest, OffscreenBufferIsRaisedForLargerImages) {
  // The model declares 320x240; a 400x300 renderer must still produce a full image.
  SceneRenderer big(model_, 400, 300);
  const Image img = big.Render(data_, Camera());
  ASSERT_EQ(img.width, 400);
  ASSERT_EQ(img.height, 300);
  EXPECT_EQ(model_->vis.global.offwidth, 320);  // the caller's model is untouched
  const double centre[3] = {0.0, 0.0, 0.35};
  const PixelCoord px = big.Project(Camera(), centre);
  EXPECT_EQ(DominantChannel(img.Pixel(static_cast<int>(px.x_px), static_cast<int>(px.y_px))), kRed);
}

TEST(SceneRendererOptionsTest, ValidateRejectsBadValues) {
  SceneRendererOptions o;
  EXPECT_EQ(o.Validate(), "");
  o.max_geoms = 0;
  EXPECT_NE(o.Validate(), "");
  o = {};
  o.font_scale = 120;
  EXPECT_NE(o.Validate(), "");
}

TEST(PngWriterTest, UnwritablePathThrowsNamingThePath) {
  Image img{2, 2, std::vector<uint8_t>(12, 128)};
  const std::string path = "/nonexistent/dir/x.png";
  try {
    WritePng(path, img);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

TEST(PngWriterTest, MalformedImageThrows) {
  EXPECT_THROW(WritePng(TempPath("bad.png"), Image{2, 2, std::vector<uint8_t>(11)}), std::runtime_error);
  EXPECT_THROW(WritePng(TempPath("bad.png"), Image{}), std::runtime_error);
}

TEST(PngWriterTest, RoundTripsThroughLibpng) {
  Image img{3, 2, {}};
  for (int i = 0; i < 18; ++i) img.rgb.push_back(static_cast<uint8_t>(i * 13));
  const std::string path = TempPath("roundtrip.png");
  WritePng(path, img);
  png_image read;
  std::memset(&read, 0, sizeof(read));
  read.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&read, path.c_str())) << read.message;
  read.format = PNG_FORMAT_RGB;
  std::vector<uint8_t> pixels(PNG_IMAGE_SIZE(read));
  ASSERT_TRUE(png_image_finish_read(&read, nullptr, pixels.data(), 0, nullptr)) << read.message;
  EXPECT_EQ(read.width, 3u);
  EXPECT_EQ(read.height, 2u);
  EXPECT_EQ(pixels, img.rgb);  // row 0 of the Image is row 0 (top) of the file
}

TEST(FilmstripTest, TileRowPlacesFramesWithWhiteGaps) {
  Image a{2, 2, std::vector<uint8_t>(12, 10)};
  Image b{3, 1, std::vector<uint8_t>(9, 20)};
  const Image row = TileRow({a, b}, 1);
  ASSERT_EQ(row.width, 2 + 1 + 3);
  ASSERT_EQ(row.height, 2);
  EXPECT_EQ(row.Pixel(1, 1)[0], 10);   // a
  EXPECT_EQ(row.Pixel(2, 0)[0], 255);  // gap
  EXPECT_EQ(row.Pixel(3, 0)[0], 20);   // b, top-aligned
  EXPECT_EQ(row.Pixel(3, 1)[0], 255);  // below the shorter frame
  EXPECT_THROW(TileRow({}, 1), std::invalid_argument);
  EXPECT_THROW(TileRow({a}, -1), std::invalid_argument);
}

TEST(FilmstripTest, TileGridWrapsRows) {
  std::vector<Image> frames;
  for (int i = 0; i < 5; ++i) frames.push_back(Image{2, 2, std::vector<uint8_t>(12, static_cast<uint8_t>(i))});
  const Image grid = TileGrid(frames, 2, 3);
  ASSERT_EQ(grid.width, 2 + 3 + 2);
  ASSERT_EQ(grid.height, 2 + 3 + 2 + 3 + 2);
  EXPECT_EQ(grid.Pixel(5, 0)[0], 1);    // frame 1: row 0, column 1
  EXPECT_EQ(grid.Pixel(0, 10)[0], 4);   // frame 4: row 2, column 0
  EXPECT_EQ(grid.Pixel(5, 10)[0], 255); // empty cell
}

TEST(OsMesaContextTest, RejectsBadSizeAndBecomesCurrent) {
  EXPECT_THROW(OsMesaContext(0, 10), std::runtime_error);
  OsMesaContext ctx(8, 8);
  EXPECT_TRUE(ctx.IsCurrent());
}

}  // namespace
}  // namespace switchopt::render
