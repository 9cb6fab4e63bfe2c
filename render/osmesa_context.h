// RAII owner of an OSMesa (software, llvmpipe) OpenGL context, for headless rendering.
//
// Process requirements (see /work/shared/facts/toolchain.md §4):
//  - link libOSMesa directly (-lOSMesa / PkgConfig::OSMESA): MuJoCo's GL loader finds
//    OSMesaGetProcAddress in the global symbol table;
//  - never load libEGL into the same process: the loader would prefer eglGetProcAddress and
//    mjr_makeContext would fail with "gladLoadGL error". The constructor checks for this.
#pragma once

#include <cstdint>
#include <vector>

// Forward declaration of OSMesa's opaque handle so that <GL/osmesa.h> (and GL headers) stay out
// of callers' translation units.
struct osmesa_context;

namespace switchopt::render {

class OsMesaContext {
 public:
  // Creates an RGBA context with a 24-bit depth and 8-bit stencil buffer, backed by a
  // width x height client buffer (pixels), and makes it current on the calling thread.
  // Throws std::runtime_error if the size is not positive, libEGL is loaded in the process,
  // or OSMesa fails to create / bind the context.
  OsMesaContext(int width, int height);
  ~OsMesaContext();

  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // Binds this context again (needed when several contexts live on one thread). Throws on failure.
  void MakeCurrent();
  bool IsCurrent() const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  osmesa_context* ctx_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::vector<uint8_t> buffer_;  // OSMesa's default framebuffer (RGBA). MuJoCo renders into its
                                 // own FBO, but a bound buffer is required for a current context.
};

}  // namespace switchopt::render
