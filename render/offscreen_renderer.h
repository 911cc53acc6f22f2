#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <opencv2/core.hpp>
#include <span>
#include <string>
#include <vector>

#include "render/ink.h"

namespace testbed::render {

class GlContext;

// Renders MuJoCo camera views offscreen into OpenCV images, optionally with pen ink on top.
//
// Owns its GL context, so several renderers can coexist; each render() makes its own context
// current. Not thread-safe: use one renderer per thread. The model must outlive the renderer.
class OffscreenRenderer {
 public:
  // width_px x height_px must fit in the model's <visual><global offwidth=.. offheight=..>
  // (MuJoCo's offscreen buffer is allocated at that size). max_extra_geoms is the scene room left
  // for decor and ink beyond the model's own geoms. Throws std::runtime_error on any failure.
  OffscreenRenderer(const mjModel* model, int width_px, int height_px, int max_extra_geoms = 20000);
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
};

}  // namespace testbed::render
