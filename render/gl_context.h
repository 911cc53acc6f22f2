#pragma once

#include <memory>
#include <string>

namespace testbed::render {

// An offscreen OpenGL context that is current on the creating thread.
//
// This is the ONLY place that knows the GL context comes from OSMesa (software rendering, no
// display, no GPU). Everything else talks plain OpenGL through MuJoCo, so a headless EGL backend
// can replace this class later without touching any other file: keep OSMesa types and headers
// out of this header (hence the pimpl).
//
// Pitfall: MuJoCo's GL loader asks the process for eglGetProcAddress before
// OSMesaGetProcAddress, so a process using this class must not load libEGL (check `ldd`).
class GlContext {
 public:
  // Creates an RGBA context with 24-bit depth, 8-bit stencil and 8-bit accumulation buffers
  // backed by a width_px x height_px client-memory framebuffer, and makes it current.
  // Throws std::runtime_error if the context cannot be created or made current.
  GlContext(int width_px, int height_px);
  ~GlContext();

  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  GlContext(GlContext&&) = delete;
  GlContext& operator=(GlContext&&) = delete;

  // Makes this context current on the calling thread. GL state is per thread, so call this before
  // any GL work if another context may have been made current since. Throws on failure.
  void make_current();

  int width() const;
  int height() const;

  // GL_VENDOR / GL_RENDERER / GL_VERSION of the current implementation, for logs and errors.
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace testbed::render
