#include "render/gl_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <fmt/format.h>

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace testbed::render {

struct GlContext::Impl {
  OSMesaContext ctx = nullptr;
  // OSMesa renders the default framebuffer into client memory that we own; MuJoCo draws into its
  // own offscreen FBO, but OSMesa still needs a valid buffer to make the context current.
  std::vector<unsigned char> buffer;
  int width = 0;
  int height = 0;
};

namespace {

// MuJoCo 2.2's GL loader (in mjr_makeContext) resolves GL functions with the first of
// eglGetProcAddress, OSMesaGetProcAddress, glXGetProcAddressARB that the process exports. With
// libEGL loaded it picks EGL, finds no EGL context, and mju_error()s "gladLoadGL error", which
// exits the process. Fail here instead, with an exception that says why.
void require_no_egl_in_process() {
  if (dlsym(RTLD_DEFAULT, "eglGetProcAddress") != nullptr) {
    throw std::runtime_error(
        "GlContext: libEGL is loaded in this process, so MuJoCo would load GL through EGL "
        "instead of OSMesa and abort; remove the libEGL dependency (check `ldd` and "
        "LD_PRELOAD)");
  }
}

}  // namespace

GlContext::GlContext(int width_px, int height_px) : impl_(std::make_unique<Impl>()) {
  if (width_px <= 0 || height_px <= 0) {
    throw std::runtime_error(
        fmt::format("GlContext: size must be positive, got {}x{}", width_px, height_px));
  }
  require_no_egl_in_process();
  impl_->width = width_px;
  impl_->height = height_px;
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, /*depthBits=*/24, /*stencilBits=*/8,
                                      /*accumBits=*/8, /*sharelist=*/nullptr);
  if (impl_->ctx == nullptr) {
    throw std::runtime_error(
        "GlContext: OSMesaCreateContextExt(OSMESA_RGBA, depth 24, stencil 8, accum 8) failed; "
        "is Mesa's libOSMesa (Debian: libosmesa6) installed and working?");
  }
  impl_->buffer.resize(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) *
                       4);
  try {
    make_current();
  } catch (...) {
    OSMesaDestroyContext(impl_->ctx);
    throw;
  }
}

GlContext::~GlContext() {
  if (impl_ != nullptr && impl_->ctx != nullptr) {
    OSMesaDestroyContext(impl_->ctx);
  }
}

void GlContext::make_current() {
  if (OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width,
                        impl_->height) == GL_FALSE) {
    throw std::runtime_error(fmt::format("GlContext: OSMesaMakeCurrent failed for a {}x{} buffer",
                                         impl_->width, impl_->height));
  }
}

int GlContext::width() const { return impl_->width; }
int GlContext::height() const { return impl_->height; }

std::string GlContext::description() const {
  // Resolve glGetString through OSMesa instead of linking it: other libraries in the process
  // (e.g. libGLX pulled in by OpenCV) may export a glvnd glGetString that knows no OSMesa context.
  using GetStringFn = const GLubyte* (*)(GLenum);
  auto get_string = reinterpret_cast<GetStringFn>(OSMesaGetProcAddress("glGetString"));
  if (get_string == nullptr) {
    return "OSMesa (glGetString unavailable)";
  }
  auto str = [&](GLenum name) {
    const GLubyte* s = get_string(name);
    return s == nullptr ? std::string("?") : std::string(reinterpret_cast<const char*>(s));
  };
  return fmt::format("OSMesa: {} / {} / {}", str(GL_VENDOR), str(GL_RENDERER), str(GL_VERSION));
}

}  // namespace testbed::render
