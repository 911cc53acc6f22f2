#include "render/offscreen_renderer.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "render/gl_context.h"

namespace testbed::render {

OffscreenRenderer::OffscreenRenderer(const mjModel* model, int width_px, int height_px,
                                     int max_extra_geoms, const RenderQuality& quality)
    : model_(model), width_(width_px), height_(height_px) {
  if (model == nullptr) {
    throw std::runtime_error("OffscreenRenderer: model is null");
  }
  if (width_px <= 0 || height_px <= 0) {
    throw std::runtime_error(
        fmt::format("OffscreenRenderer: size must be positive, got {}x{}", width_px, height_px));
  }
  if (quality.shadow_size_px == 0 || quality.shadow_size_px < -1 || quality.msaa_samples < -1) {
    throw std::runtime_error(fmt::format(
        "OffscreenRenderer: shadow_size_px must be > 0 (or -1: the model's) and msaa_samples >= 0 "
        "(or -1), got {} and {}",
        quality.shadow_size_px, quality.msaa_samples));
  }
  if (max_extra_geoms < 0) {
    throw std::runtime_error(
        fmt::format("OffscreenRenderer: max_extra_geoms must be >= 0, got {}", max_extra_geoms));
  }
  const int offwidth = model->vis.global.offwidth;
  const int offheight = model->vis.global.offheight;
  if (width_px > offwidth || height_px > offheight) {
    throw std::runtime_error(fmt::format(
        "OffscreenRenderer: requested {}x{} px exceeds the model's offscreen buffer {}x{} px; "
        "raise <visual><global offwidth=\"{}\" offheight=\"{}\"/> in the MJCF",
        width_px, height_px, offwidth, offheight, std::max(width_px, offwidth),
        std::max(height_px, offheight)));
  }

  // Before any GL resource exists, so a misconfigured sheet throws with nothing to free.
  paper_ink_ = PaperInkTexture::find(model_);
  gl_ = std::make_unique<GlContext>(width_px, height_px);

  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model_, &scene_, model_->ngeom + max_extra_geoms);
  scene_.flags[mjRND_SHADOW] = quality.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = quality.reflections ? 1 : 0;
  if (quality.shadow_size_px > 0 || quality.msaa_samples >= 0) {
    // mjr_makeContext sizes the shadow map and the multisampled buffer from the model's
    // <quality>: give it a copy that says otherwise (it keeps no pointer to the model).
    mjModel* sized = mj_copyModel(nullptr, model_);
    if (quality.shadow_size_px > 0) sized->vis.quality.shadowsize = quality.shadow_size_px;
    if (quality.msaa_samples >= 0) sized->vis.quality.offsamples = quality.msaa_samples;
    mjr_makeContext(sized, &context_, mjFONTSCALE_150);
    mj_deleteModel(sized);
  } else {
    mjr_makeContext(model_, &context_, mjFONTSCALE_150);
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  // mjr_setBuffer silently falls back to the window buffer when the offscreen FBO could not be
  // created, which would read back the wrong (tiny OSMesa) buffer.
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    const std::string gl = gl_->description();
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw std::runtime_error(fmt::format(
        "OffscreenRenderer: MuJoCo could not select its offscreen framebuffer ({})", gl));
  }
  rgb_.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3);
}

OffscreenRenderer::~OffscreenRenderer() {
  try {
    gl_->make_current();
  } catch (...) {
    // Freeing without a current context leaks GL names but is otherwise harmless; never throw.
  }
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

std::vector<std::string> OffscreenRenderer::camera_names() const {
  std::vector<std::string> names;
  for (int i = 0; i < model_->ncam; ++i) {
    const char* name = mj_id2name(model_, mjOBJ_CAMERA, i);
    names.emplace_back(name != nullptr ? name : fmt::format("<unnamed #{}>", i));
  }
  return names;
}

std::string OffscreenRenderer::gl_description() const { return gl_->description(); }

int OffscreenRenderer::camera_id(const std::string& camera_name) const {
  const int id = mj_name2id(model_, mjOBJ_CAMERA, camera_name.c_str());
  if (id < 0) {
    throw std::runtime_error(
        fmt::format("OffscreenRenderer: unknown camera \"{}\"; the model has {} camera(s): [{}]",
                    camera_name, model_->ncam, fmt::join(camera_names(), ", ")));
  }
  return id;
}

cv::Mat OffscreenRenderer::render(const mjData* data, const std::string& camera_name,
                                  std::span<const InkSegment> ink) {
  if (data == nullptr) {
    throw std::runtime_error("OffscreenRenderer: data is null");
  }
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = camera_id(camera_name);
  gl_->make_current();
  // mjv_updateScene takes a non-const mjData* (MuJoCo's C API is not const-correct) but only reads
  // the simulation state. Do not step `data` on another thread meanwhile.
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr, &camera_, mjCAT_ALL,
                  &scene_);
  add_ink(ink);
  upload_ink_texture();
  mjr_render(mjrRect{0, 0, width_, height_}, &scene_, &context_);
  return read_pixels();
}

cv::Mat OffscreenRenderer::read_pixels() {
  gl_->make_current();
  mjr_readPixels(rgb_.data(), nullptr, mjrRect{0, 0, width_, height_}, &context_);
  // OpenGL rows run bottom-up and are RGB; OpenCV wants top-down BGR.
  const cv::Mat gl_rgb(height_, width_, CV_8UC3, rgb_.data());
  cv::Mat bgr;
  cv::flip(gl_rgb, bgr, 0);
  cv::cvtColor(bgr, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

void OffscreenRenderer::paint_ink(const mjData* data, std::span<const InkSegment> new_segments) {
  if (!paper_ink_.has_value()) {
    throw std::runtime_error(
        "OffscreenRenderer: paint_ink needs a geom \"paper\" with a 2D texture in the model; "
        "pass the ink to render() instead");
  }
  paper_ink_->paint(new_segments,
                    PaperInkTexture::geom_pose_W(model_, data, paper_ink_->geom_id()));
}

void OffscreenRenderer::upload_ink_texture() {
  if (!paper_ink_.has_value() || paper_ink_->dirty_rect().empty()) {
    return;
  }
  const cv::Rect& r = paper_ink_->dirty_rect();
  const cv::Mat& rgb = paper_ink_->image_rgb();
  gl_->update_texture_rgb(context_.texture[paper_ink_->texture_id()], r.x, r.y, r.width, r.height,
                          rgb.ptr(r.y, r.x), rgb.cols, ink_mipmaps_);
  paper_ink_->clear_dirty();
}

void OffscreenRenderer::add_ink(std::span<const InkSegment> ink) {
  ink_stats_ = InkStats{};
  ink_stats_.requested = ink.size();
  if (ink.empty()) {
    return;
  }
  const auto free_geoms = static_cast<std::size_t>(scene_.maxgeom - scene_.ngeom);
  const std::vector<InkSegment> fitted = fit_ink_to_budget(ink, free_geoms, &ink_stats_);
  if (ink_stats_.dropped > 0 && !warned_ink_dropped_) {
    // Loud once rather than every frame: the caller should raise max_extra_geoms.
    std::fputs(fmt::format("OffscreenRenderer: {} ink segments do not fit into {} free scene "
                           "geoms even after merging; dropping the oldest {} (raise "
                           "max_extra_geoms). Reported once per renderer.\n",
                           ink_stats_.requested, free_geoms, ink_stats_.dropped)
                   .c_str(),
               stderr);
    warned_ink_dropped_ = true;
  }
  for (const InkSegment& segment : fitted) {
    make_ink_geom(segment, ink_shape_, &scene_.geoms[scene_.ngeom]);
    ++scene_.ngeom;
  }
}

}  // namespace testbed::render
