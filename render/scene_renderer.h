// Off-screen renderer of a MuJoCo model/data pair to RGB images (OSMesa, software llvmpipe).
//
// Usage:
//   SceneRenderer r(m, 640, 480);                 // ~0.3-0.5 s: GL context + MuJoCo resources
//   CameraPose cam{{0.4, 0, 0.5}, 2.5, 90, -20};
//   Image img = r.Render(d, cam, {LineStrip{...}, SphereMarker{...}}, "t = 1.2 s");
//   WritePng("frame.png", img);
//
// Offscreen buffer size: MuJoCo renders into an FBO sized by <visual><global offwidth offheight/>
// (default 640x480). The caller does NOT need to set them: if the model's buffer is smaller than
// the requested image, the constructor makes a temporary copy of the model with offwidth /
// offheight raised, creates the GL resources from it and deletes it (the caller's model is never
// modified). Models that are already big enough are not copied.
//
// Determinism: the same model, data, camera, overlays and label give the same pixels (and so the
// same PNG bytes) on llvmpipe.
//
// Threads: one renderer per thread. Render() makes its own GL context current, so several
// renderers can be used in turn on one thread.
//
// Errors: GL failures inside MuJoCo (mjr_makeContext) go through mju_user_error. Install a
// non-interactive handler (e.g. one that throws or exits) before constructing a renderer; the
// default handler waits on stdin.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "render/camera.h"
#include "render/image.h"
#include "render/osmesa_context.h"
#include "render/overlay.h"

namespace switchopt::render {

struct SceneRendererOptions {
  int max_geoms = 5000;     // capacity of the mjvScene: model geoms plus overlay geoms
  bool shadows = true;      // light shadows (the most expensive effect on llvmpipe)
  bool reflections = true;  // reflective materials (floors with reflectance > 0)
  int font_scale = 100;     // mjtFontScale for the text label: 50, 100, 150, 200, 250 or 300

  // Empty if valid, else a readable one-line reason.
  std::string Validate() const;
};

class SceneRenderer {
 public:
  // `m` must outlive the renderer; it is not modified. Images are width x height pixels.
  // Throws std::invalid_argument for bad options / sizes and std::runtime_error if the GL
  // context or offscreen buffer cannot be set up.
  SceneRenderer(const mjModel* m, int width, int height, const SceneRendererOptions& options = {});
  ~SceneRenderer();

  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Renders data `d` (of the model given at construction; positions from its last
  // mj_forward / mj_kinematics) seen from the free camera `cam`, with `extras` added to the
  // scene and, if non-empty, `label` drawn as text in the top-left corner ('\n' separates lines).
  // `d` is logically const: MuJoCo uses its scratch stack temporarily while building the scene,
  // so do not use `d` from another thread meanwhile.
  // Overlay geoms that do not fit into max_geoms are dropped; see last_dropped_geoms().
  Image Render(const mjData* d, const CameraPose& cam, const std::vector<Overlay>& extras = {},
               const std::string& label = {});

  // Where world point p_world (m) appears in this renderer's images; see camera.h for the
  // formula (uses the model's vis.global.fovy).
  PixelCoord Project(const CameraPose& cam, const double p_world[3]) const;

  // Overlay geoms dropped by the last Render() because the scene was full (0 = none).
  int last_dropped_geoms() const { return last_dropped_geoms_; }

  int width() const { return width_; }
  int height() const { return height_; }

  // Visualization flags (which geom groups, frames, contacts, ...) used by Render().
  mjvOption& option() { return option_; }
  // The scene of the last Render(), e.g. to inspect scene().camera.
  const mjvScene& scene() const { return scene_; }

 private:
  // mjr_makeContext with an offscreen buffer of at least width_ x height_; throws on failure.
  void MakeGlResources();
  // Appends the geoms of one overlay; returns how many geoms had to be dropped.
  int AddOverlay(const Overlay& overlay);

  const mjModel* model_;
  int width_;
  int height_;
  SceneRendererOptions options_;
  OsMesaContext gl_;  // declared before the MuJoCo resources: created first, destroyed last
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  std::vector<uint8_t> readback_;  // bottom-up rows from mjr_readPixels
  int last_dropped_geoms_ = 0;
};

}  // namespace switchopt::render
