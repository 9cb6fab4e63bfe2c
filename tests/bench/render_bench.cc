// Timings of render/ on llvmpipe: GL context + MuJoCo resource setup, and one 640x480 frame
// (mjv_updateScene + mjr_render + RGB readback + row flip), with and without shadows.
// Reports only; run e.g. `render_bench --benchmark_repetitions=3`.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "render/png_writer.h"
#include "render/scene_renderer.h"

namespace switchopt::render {
namespace {

constexpr char kXml[] = R"(
<mujoco model="render_bench">
  <worldbody>
    <light directional="true" pos="0 0 3" dir="0 0 -1" castshadow="true"/>
    <geom type="plane" size="3 3 0.1" rgba="0.5 0.5 0.5 1"/>
    <geom type="box" pos="0.8 0 0.375" size="0.25 0.3 0.375" rgba="0.15 0.25 0.85 1"/>
    <body><geom type="capsule" fromto="0 0 0.06 0 0 0.64" size="0.06" rgba="0.9 0.1 0.1 1"/></body>
  </worldbody>
</mujoco>
)";

void MjError(const char* msg) {
  std::fprintf(stderr, "MuJoCo error: %s\n", msg);
  std::exit(2);
}

struct Scene {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  Scene() {
    mju_user_error = MjError;  // before any other MuJoCo call (default waits on stdin)
    std::unique_ptr<mjVFS> vfs(new mjVFS);
    mj_defaultVFS(vfs.get());
    const int len = static_cast<int>(std::strlen(kXml));
    mj_makeEmptyFileVFS(vfs.get(), "b.xml", len);
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "b.xml")], kXml, len);
    char err[1000] = "";
    m = mj_loadXML("b.xml", vfs.get(), err, sizeof(err));
    mj_deleteVFS(vfs.get());
    if (!m) MjError(err);
    d = mj_makeData(m);
    mj_forward(m, d);
  }
};
Scene& GetScene() {
  static Scene scene;
  return scene;
}

CameraPose Camera() {
  CameraPose cam;
  cam.lookat[0] = 0.4;
  cam.lookat[2] = 0.45;
  cam.distance_m = 2.6;
  return cam;
}

void BM_ContextSetup640x480(benchmark::State& state) {
  Scene& s = GetScene();
  for (auto _ : state) {
    SceneRenderer r(s.m, 640, 480);
    benchmark::DoNotOptimize(&r);
  }
}
BENCHMARK(BM_ContextSetup640x480)->Unit(benchmark::kMillisecond)->Iterations(3);

// Arg: 1 = shadows and reflections on (the default), 0 = off.
void BM_Frame640x480(benchmark::State& state) {
  Scene& s = GetScene();
  SceneRendererOptions options;
  options.shadows = options.reflections = state.range(0) != 0;
  SceneRenderer r(s.m, 640, 480, options);
  const std::vector<Overlay> extras = {LineStrip{{{-0.5, -0.5, 0.1}, {0.5, -0.5, 0.9}, {1, 0, 1}}, {1, 1, 0, 1}, 2}};
  r.Render(s.d, Camera(), extras, "warm-up");
  for (auto _ : state) {
    Image img = r.Render(s.d, Camera(), extras, "frame");
    benchmark::DoNotOptimize(img.rgb.data());
  }
}
BENCHMARK(BM_Frame640x480)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(20);

void BM_WritePng640x480(benchmark::State& state) {
  Scene& s = GetScene();
  SceneRenderer r(s.m, 640, 480);
  const Image img = r.Render(s.d, Camera());
  for (auto _ : state) WritePng("/tmp/switchopt_render_bench.png", img);
}
BENCHMARK(BM_WritePng640x480)->Unit(benchmark::kMillisecond)->Iterations(10);

}  // namespace
}  // namespace switchopt::render
