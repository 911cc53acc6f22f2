#pragma once

#include <memory>
#include <string>

namespace testbed::render {

// How GlContext::update_texture_rgb keeps a texture's mip levels (see there).
enum class MipmapPolicy { kRegenerate, kDisable };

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

  // Replaces texels [x_px, x_px + width_px) x [y_px, y_px + height_px) of mip level 0 of the 2D
  // texture object `texture_name` (e.g. mjrContext::texture[texid]) with tightly packed RGB bytes.
  // `rgb` points at texel (x_px, y_px) of a CPU image whose rows are row_length_px texels long,
  // so a sub-rectangle of a full copy is uploaded without repacking. Row y_px is the texture's
  // t = y_px / height row, i.e. the order of mjModel::tex_rgb. The context must be current.
  //
  // MuJoCo samples 2D textures with mipmaps; an updated level 0 would not show where the
  // texture is minified (the other levels keep the old image). `mipmaps` says how to keep them:
  // kRegenerate rebuilds every level (costs the whole texture, not the rectangle) and biases
  // sampling 1.5 levels finer (sharper strokes on a sheet seen at a grazing angle), kDisable
  // switches the texture to GL_LINEAR minification (cheap, but thin lines alias where the
  // texture is minified). Restores the texture binding and GL_UNPACK_* state. Throws on a GL
  // error.
  void update_texture_rgb(unsigned texture_name, int x_px, int y_px, int width_px, int height_px,
                          const unsigned char* rgb, int row_length_px, MipmapPolicy mipmaps);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace testbed::render
