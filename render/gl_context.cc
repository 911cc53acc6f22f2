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

// Mip level bias of a regenerated texture. GL picks the level from the longer axis of a pixel's
// footprint, so a sheet seen at a grazing angle (the tool_closeup camera) blurs sub-millimetre
// strokes into a faint trace along the short axis; 1.5 levels finer keeps them about as dark as the
// decor-geom ink there while still averaging where the sheet is far (checked by eye on the demo's
// cameras; tests/render/paper_ink_texture_test.cc checks both ends).
constexpr GLfloat kMipmapLodBias = -1.5f;

// The few GL entry points update_texture_rgb needs, resolved through OSMesa for the reason given in
// description(): a glvnd libGL/libGLX in the process may shadow the linked symbols.
struct TextureFns {
  void (*get_integerv)(GLenum, GLint*) = nullptr;
  void (*bind_texture)(GLenum, GLuint) = nullptr;
  void (*pixel_storei)(GLenum, GLint) = nullptr;
  void (*tex_sub_image_2d)(GLenum, GLint, GLint, GLint, GLsizei, GLsizei, GLenum, GLenum,
                           const void*) = nullptr;
  void (*tex_parameteri)(GLenum, GLenum, GLint) = nullptr;
  void (*tex_parameterf)(GLenum, GLenum, GLfloat) = nullptr;
  void (*generate_mipmap)(GLenum) = nullptr;
  GLenum (*get_error)() = nullptr;
};

template <typename Fn>
void resolve(const char* name, Fn* fn) {
  *fn = reinterpret_cast<Fn>(OSMesaGetProcAddress(name));
  if (*fn == nullptr) {
    throw std::runtime_error(fmt::format("GlContext: OSMesa does not export {}", name));
  }
}

const TextureFns& texture_fns() {
  static const TextureFns fns = [] {
    TextureFns f;
    resolve("glGetIntegerv", &f.get_integerv);
    resolve("glBindTexture", &f.bind_texture);
    resolve("glPixelStorei", &f.pixel_storei);
    resolve("glTexSubImage2D", &f.tex_sub_image_2d);
    resolve("glTexParameteri", &f.tex_parameteri);
    resolve("glTexParameterf", &f.tex_parameterf);
    resolve("glGenerateMipmap", &f.generate_mipmap);
    resolve("glGetError", &f.get_error);
    return f;
  }();
  return fns;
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

void GlContext::update_texture_rgb(unsigned texture_name, int x_px, int y_px, int width_px,
                                   int height_px, const unsigned char* rgb, int row_length_px,
                                   MipmapPolicy mipmaps) {
  if (width_px <= 0 || height_px <= 0) {
    return;
  }
  const TextureFns& gl = texture_fns();
  // Earlier errors (MuJoCo's) are not ours to report: clear them so the check below is exact.
  // Bounded: GL keeps at most one flag per error kind.
  for (int i = 0; i < 16 && gl.get_error() != GL_NO_ERROR; ++i) {
  }
  GLint old_binding = 0, old_row_length = 0, old_alignment = 0, old_skip_pixels = 0,
        old_skip_rows = 0;
  gl.get_integerv(GL_TEXTURE_BINDING_2D, &old_binding);
  gl.get_integerv(GL_UNPACK_ROW_LENGTH, &old_row_length);
  gl.get_integerv(GL_UNPACK_ALIGNMENT, &old_alignment);
  gl.get_integerv(GL_UNPACK_SKIP_PIXELS, &old_skip_pixels);
  gl.get_integerv(GL_UNPACK_SKIP_ROWS, &old_skip_rows);

  gl.bind_texture(GL_TEXTURE_2D, texture_name);
  // RGB rows of an odd width are not 4-byte aligned; the row length lets a sub-rectangle of the
  // full CPU copy be uploaded in place.
  gl.pixel_storei(GL_UNPACK_ROW_LENGTH, row_length_px);
  gl.pixel_storei(GL_UNPACK_ALIGNMENT, 1);
  gl.pixel_storei(GL_UNPACK_SKIP_PIXELS, 0);
  gl.pixel_storei(GL_UNPACK_SKIP_ROWS, 0);
  gl.tex_sub_image_2d(GL_TEXTURE_2D, 0, x_px, y_px, width_px, height_px, GL_RGB, GL_UNSIGNED_BYTE,
                      rgb);
  if (mipmaps == MipmapPolicy::kRegenerate) {
    gl.generate_mipmap(GL_TEXTURE_2D);
    gl.tex_parameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, kMipmapLodBias);
  } else {
    // Sample level 0 only, so the mip levels MuJoCo built from the blank sheet are never seen.
    gl.tex_parameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  }
  const GLenum error = gl.get_error();

  gl.pixel_storei(GL_UNPACK_ROW_LENGTH, old_row_length);
  gl.pixel_storei(GL_UNPACK_ALIGNMENT, old_alignment);
  gl.pixel_storei(GL_UNPACK_SKIP_PIXELS, old_skip_pixels);
  gl.pixel_storei(GL_UNPACK_SKIP_ROWS, old_skip_rows);
  gl.bind_texture(GL_TEXTURE_2D, static_cast<GLuint>(old_binding));
  if (error != GL_NO_ERROR) {
    throw std::runtime_error(fmt::format(
        "GlContext: updating texels [{}, {}) x [{}, {}) of texture {} failed with GL error 0x{:x}",
        x_px, x_px + width_px, y_px, y_px + height_px, texture_name, error));
  }
}

}  // namespace testbed::render
