#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace switchopt::render {
namespace {

// Checks before any GL work, so that the OSMesa context is never created for invalid input.
int CheckedSize(int value, const char* what) {
  if (value <= 0) {
    throw std::invalid_argument(std::string("SceneRenderer: ") + what + " must be positive, got " +
                                std::to_string(value));
  }
  return value;
}

const mjModel* CheckedModel(const mjModel* m, const SceneRendererOptions& options) {
  if (!m) throw std::invalid_argument("SceneRenderer: model is null");
  const std::string error = options.Validate();
  if (!error.empty()) throw std::invalid_argument("SceneRenderer: " + error);
  return m;
}

}  // namespace

std::string SceneRendererOptions::Validate() const {
  if (max_geoms <= 0) return "max_geoms must be positive, got " + std::to_string(max_geoms);
  if (font_scale < 50 || font_scale > 300 || font_scale % 50 != 0) {
    return "font_scale must be one of 50, 100, ..., 300, got " + std::to_string(font_scale);
  }
  return {};
}

SceneRenderer::SceneRenderer(const mjModel* m, int width, int height, const SceneRendererOptions& options)
    : model_(CheckedModel(m, options)),
      width_(CheckedSize(width, "width")),
      height_(CheckedSize(height, "height")),
      options_(options),
      gl_(width, height) {
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model_, &scene_, options_.max_geoms);
  try {
    MakeGlResources();
  } catch (...) {  // e.g. a throwing mju_user_error inside mjr_makeContext
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw;
  }
  readback_.resize(static_cast<size_t>(width) * height * 3);
}

void SceneRenderer::MakeGlResources() {
  // The offscreen FBO size is read from the model. Raise it on a temporary copy if needed rather
  // than asking every caller to edit their MJCF.
  if (model_->vis.global.offwidth >= width_ && model_->vis.global.offheight >= height_) {
    mjr_makeContext(model_, &context_, options_.font_scale);
  } else {
    // Only the GL resources are made from the copy; it is deleted on return, nothing refers to it.
    std::unique_ptr<mjModel, void (*)(mjModel*)> copy(mj_copyModel(nullptr, model_), mj_deleteModel);
    if (!copy) throw std::runtime_error("SceneRenderer: mj_copyModel failed (out of memory?)");
    copy->vis.global.offwidth = std::max(copy->vis.global.offwidth, width_);
    copy->vis.global.offheight = std::max(copy->vis.global.offheight, height_);
    mjr_makeContext(copy.get(), &context_, options_.font_scale);
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN || context_.offWidth < width_ || context_.offHeight < height_) {
    const std::string got = std::to_string(context_.offWidth) + "x" + std::to_string(context_.offHeight);
    throw std::runtime_error("SceneRenderer: offscreen framebuffer unavailable (got " + got + ", need " +
                             std::to_string(width_) + "x" + std::to_string(height_) + ")");
  }
}

SceneRenderer::~SceneRenderer() {
  // mjr_freeContext deletes GL objects, so our context must be the current one.
  if (!gl_.IsCurrent()) {
    try {
      gl_.MakeCurrent();
    } catch (...) {
    }
  }
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

PixelCoord SceneRenderer::Project(const CameraPose& cam, const double p_world[3]) const {
  return ProjectToPixel(cam, model_->vis.global.fovy, width_, height_, p_world);
}

int SceneRenderer::AddOverlay(const Overlay& overlay) {
  int dropped = 0;
  auto next_geom = [&]() -> mjvGeom* {
    if (scene_.ngeom >= scene_.maxgeom) {
      ++dropped;
      return nullptr;
    }
    return &scene_.geoms[scene_.ngeom];
  };
  if (const auto* line = std::get_if<LineStrip>(&overlay)) {
    for (size_t i = 1; i < line->points_m.size(); ++i) {
      const Vec3& a = line->points_m[i - 1];
      const Vec3& b = line->points_m[i];
      // A zero-length connector has no direction (mjv_makeConnector would divide by zero).
      if (std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]) < 1e-9) continue;
      mjvGeom* g = next_geom();
      if (!g) continue;
      mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, line->rgba.data());
      mjv_makeConnector(g, mjGEOM_LINE, line->width_px, a[0], a[1], a[2], b[0], b[1], b[2]);
      ++scene_.ngeom;
    }
  } else if (const auto* sphere = std::get_if<SphereMarker>(&overlay)) {
    if (mjvGeom* g = next_geom()) {
      const mjtNum size[3] = {sphere->radius_m, sphere->radius_m, sphere->radius_m};
      const mjtNum pos[3] = {sphere->pos_m[0], sphere->pos_m[1], sphere->pos_m[2]};
      mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, sphere->rgba.data());
      ++scene_.ngeom;
    }
  }
  return dropped;
}

Image SceneRenderer::Render(const mjData* d, const CameraPose& cam, const std::vector<Overlay>& extras,
                            const std::string& label) {
  if (!d) throw std::invalid_argument("SceneRenderer::Render: data is null");
  if (!gl_.IsCurrent()) gl_.MakeCurrent();

  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) camera.lookat[i] = cam.lookat[i];
  camera.distance = cam.distance_m;
  camera.azimuth = cam.azimuth_deg;
  camera.elevation = cam.elevation_deg;

  // mjv_updateScene takes a non-const mjData only to use its scratch stack (restored on return).
  mjv_updateScene(model_, const_cast<mjData*>(d), &option_, nullptr, &camera, mjCAT_ALL, &scene_);
  last_dropped_geoms_ = 0;
  for (const Overlay& overlay : extras) last_dropped_geoms_ += AddOverlay(overlay);

  scene_.flags[mjRND_SHADOW] = options_.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = options_.reflections ? 1 : 0;

  const mjrRect viewport = {0, 0, width_, height_};
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(viewport, &scene_, &context_);
  if (!label.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, label.c_str(), nullptr, &context_);
  }
  mjr_readPixels(readback_.data(), nullptr, viewport, &context_);

  // OpenGL rows are bottom-up; Image rows are top-down.
  Image image;
  image.width = width_;
  image.height = height_;
  image.rgb.resize(readback_.size());
  const size_t row_bytes = static_cast<size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) {
    std::memcpy(image.rgb.data() + static_cast<size_t>(y) * row_bytes,
                readback_.data() + static_cast<size_t>(height_ - 1 - y) * row_bytes, row_bytes);
  }
  return image;
}

}  // namespace switchopt::render
