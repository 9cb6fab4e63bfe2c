#include "render/camera.h"

#include <cmath>

#include "models/angles.h"

namespace switchopt::render {
namespace {
double Dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
}  // namespace

CameraFrame FreeCameraFrame(const CameraPose& cam) {
  // Same formulas as mjv_updateCamera (mjCAMERA_FREE) in MuJoCo 2.2.
  const double a = cam.azimuth_deg * kPi / 180.0;
  const double e = cam.elevation_deg * kPi / 180.0;
  const double ca = std::cos(a), sa = std::sin(a), ce = std::cos(e), se = std::sin(e);
  CameraFrame f{};
  f.forward[0] = ce * ca;
  f.forward[1] = ce * sa;
  f.forward[2] = se;
  f.up[0] = -se * ca;
  f.up[1] = -se * sa;
  f.up[2] = ce;
  // right = forward x up
  f.right[0] = f.forward[1] * f.up[2] - f.forward[2] * f.up[1];
  f.right[1] = f.forward[2] * f.up[0] - f.forward[0] * f.up[2];
  f.right[2] = f.forward[0] * f.up[1] - f.forward[1] * f.up[0];
  for (int i = 0; i < 3; ++i) f.position[i] = cam.lookat[i] - cam.distance_m * f.forward[i];
  return f;
}

PixelCoord ProjectToPixel(const CameraPose& cam, double fovy_deg, int width, int height,
                          const double p_world[3]) {
  const CameraFrame f = FreeCameraFrame(cam);
  const double d[3] = {p_world[0] - f.position[0], p_world[1] - f.position[1],
                       p_world[2] - f.position[2]};
  const double x = Dot(d, f.right), y = Dot(d, f.up), z = Dot(d, f.forward);
  PixelCoord out;
  out.depth_m = z;
  out.in_front = z > 0;
  if (!out.in_front) return out;
  const double tan_half_fovy = std::tan(0.5 * fovy_deg * kPi / 180.0);
  const double aspect = static_cast<double>(width) / height;
  out.x_px = 0.5 * width * (1.0 + x / (z * aspect * tan_half_fovy));
  out.y_px = 0.5 * height * (1.0 - y / (z * tan_half_fovy));
  out.in_image = out.x_px >= 0 && out.x_px < width && out.y_px >= 0 && out.y_px < height;
  return out;
}

}  // namespace switchopt::render
