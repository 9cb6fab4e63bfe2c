#include "render/osmesa_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace switchopt::render {

OsMesaContext::OsMesaContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::runtime_error("OsMesaContext: invalid size " + std::to_string(width) + "x" +
                             std::to_string(height));
  }
  // MuJoCo's glad loader takes the first of eglGetProcAddress / OSMesaGetProcAddress /
  // glXGetProcAddressARB found via dlopen(NULL); EGL would win and break mjr_makeContext.
  if (dlsym(RTLD_DEFAULT, "eglGetProcAddress") != nullptr) {
    throw std::runtime_error(
        "OsMesaContext: libEGL is loaded in this process; MuJoCo would load GL through EGL and "
        "fail. Do not link EGL (e.g. OpenGL::EGL) into OSMesa-rendering binaries");
  }
  ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, /*depthBits=*/24, /*stencilBits=*/8, /*accumBits=*/0,
                                /*sharelist=*/nullptr);
  if (!ctx_) {
    throw std::runtime_error("OsMesaContext: OSMesaCreateContextExt(RGBA, depth 24, stencil 8) failed");
  }
  buffer_.resize(static_cast<size_t>(width) * height * 4);
  try {
    MakeCurrent();
  } catch (...) {
    OSMesaDestroyContext(ctx_);
    throw;
  }
}

OsMesaContext::~OsMesaContext() {
  if (!ctx_) return;
  // Unbind first so no thread keeps a dangling current context.
  if (IsCurrent()) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx_);
}

void OsMesaContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OsMesaContext: OSMesaMakeCurrent failed for " + std::to_string(width_) +
                             "x" + std::to_string(height_));
  }
}

bool OsMesaContext::IsCurrent() const { return OSMesaGetCurrentContext() == ctx_; }

}  // namespace switchopt::render
