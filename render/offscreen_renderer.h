#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "render/gl_context.h"
#include "render/ink.h"
#include "render/paper_ink_texture.h"

namespace testbed::render {

// What a frame costs against how it looks (llvmpipe renders the shadow map like any other pixel:
// a 4096 px map is 16.7 M texels per light per frame). The defaults keep the model's look.
struct RenderQuality {
  bool shadows = true;
  bool reflections = true;
  int shadow_size_px = -1;  // the shadow map's side; -1: the model's <quality shadowsize>
  int msaa_samples = -1;    // offscreen multisampling; -1: the model's <quality offsamples>
};

// Renders MuJoCo camera views offscreen into OpenCV images, optionally with pen ink on top.
//
// Two ways to show ink. When the model has a geom "paper" with a 2D texture (PaperInkTexture),
// paint_ink() paints segments into that texture once, persistently, and the next render()
// uploads only the changed texels: a frame then costs the same for any amount of ink. Otherwise
// render(data, camera, ink) draws the ink it is handed as one decor geom per (merged) segment,
// every frame.
//
// Owns its GL context, so several renderers can coexist; each render() makes its own context
// current. Not thread-safe: use one renderer per thread. The model must outlive the renderer.
class OffscreenRenderer {
 public:
  // width_px x height_px must fit in the model's <visual><global offwidth=.. offheight=..>
  // (MuJoCo's offscreen buffer is allocated at that size). max_extra_geoms is the scene room left
  // for decor and ink beyond the model's own geoms. Throws std::runtime_error on any failure.
  OffscreenRenderer(const mjModel* model, int width_px, int height_px, int max_extra_geoms = 20000,
                    const RenderQuality& quality = {});
  ~OffscreenRenderer();

  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;
  OffscreenRenderer(OffscreenRenderer&&) = delete;
  OffscreenRenderer& operator=(OffscreenRenderer&&) = delete;

  // Renders `data` (kinematics must be up to date, e.g. after mj_forward/mj_step) from the named
  // model camera and returns a new height x width CV_8UC3 image in BGR order, top row first, ready
  // for cv::imwrite. `ink` is chronological (oldest first); if it exceeds the free scene geoms it
  // is merged/decimated (see fit_ink_to_budget) and last_ink_stats() says how.
  // Throws std::runtime_error for an unknown camera (the message lists the model's cameras).
  cv::Mat render(const mjData* data, const std::string& camera_name,
                 std::span<const InkSegment> ink = {});

  // Reads back the most recently rendered frame again, without rendering. Exists so the cost of
  // the GPU->CPU copy can be measured apart from drawing.
  cv::Mat read_pixels();

  // True when the model's "paper" geom has a 2D texture that paint_ink() can paint.
  bool has_ink_texture() const { return paper_ink_.has_value(); }

  // Paints new ink (world frame W, metres; only segments not painted before) into the paper
  // texture, with the paper at its pose in `data`. Persistent and incremental: the ink stays
  // until the renderer is destroyed, and the next render() uploads only the texels it changed.
  // Throws std::runtime_error when !has_ink_texture().
  void paint_ink(const mjData* data, std::span<const InkSegment> new_segments);

  // The paper texture's CPU side (texel mapping, dirty rectangle), or nullptr without one.
  const PaperInkTexture* ink_texture() const {
    return paper_ink_.has_value() ? &*paper_ink_ : nullptr;
  }

  // How the paper texture's mip levels follow the ink (GlContext::update_texture_rgb).
  // kRegenerate by default: minified views (an overview camera) then average thin strokes
  // instead of aliasing them, for a per-upload cost that depends on the texture size only.
  void set_ink_mipmaps(MipmapPolicy policy) { ink_mipmaps_ = policy; }

  // Capsules by default; kBox renders ~5x faster under OSMesa (see InkShape).
  void set_ink_shape(InkShape shape) { ink_shape_ = shape; }
  InkShape ink_shape() const { return ink_shape_; }

  int width() const { return width_; }
  int height() const { return height_; }
  const InkStats& last_ink_stats() const { return ink_stats_; }
  std::vector<std::string> camera_names() const;
  std::string gl_description() const;

 private:
  int camera_id(const std::string& camera_name) const;
  void add_ink(std::span<const InkSegment> ink);
  void upload_ink_texture();

  const mjModel* model_;
  int width_;
  int height_;
  // Declared first so it is destroyed last: freeing the MuJoCo GL resources needs the context.
  std::unique_ptr<GlContext> gl_;
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjrContext context_;
  std::vector<unsigned char> rgb_;  // readback buffer, reused to avoid a per-frame allocation
  InkStats ink_stats_;
  InkShape ink_shape_ = InkShape::kCapsule;
  bool warned_ink_dropped_ = false;
  std::optional<PaperInkTexture> paper_ink_;
  MipmapPolicy ink_mipmaps_ = MipmapPolicy::kRegenerate;
};

}  // namespace testbed::render
