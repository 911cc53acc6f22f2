#include "runner/render_observer.h"

#include <fmt/format.h>

#include <stdexcept>

#include "outputs/paper_image.h"

namespace testbed::runner {

RenderObserver::RenderObserver(const sim::World& world, const scenario::RenderConfig& config,
                               const std::filesystem::path& out_dir, const tool::InkRecorder* ink,
                               double pen_width_m)
    : config_(config),
      renderer_(world.model(), config.width_px, config.height_px, 20000,
                render::RenderQuality{config.shadows, config.reflections,
                                      config.shadow_size_px > 0 ? config.shadow_size_px : -1,
                                      config.msaa_samples}),
      // PNG stills are written here at their own rate, not by the recorder at the video rate.
      recorder_(out_dir, config.cameras, config.fps, config.width_px, config.height_px, false),
      writer_(recorder_, [](const std::filesystem::path& file,
                            const cv::Mat& image) { outputs::write_png(file, image); }),
      ink_(ink),
      pen_width_m_(pen_width_m),
      frames_dir_(out_dir / "frames") {
  if (config_.png_frames) {
    for (const auto& camera : config_.cameras)
      std::filesystem::create_directories(frames_dir_ / camera);
  }
}

void RenderObserver::update_ink_segments(const sim::World& world) {
  if (!ink_) return;
  const auto& samples = ink_->samples();
  if (samples.size() == ink_samples_used_) return;
  const Eigen::Isometry3d X_W_base = world.site_pose_W("base");
  // With an ink texture the new segments are painted once and forgotten (a frame then costs the
  // same however much ink there is); without one every frame redraws all of them as geoms.
  const bool texture = renderer_.has_ink_texture();
  std::vector<render::InkSegment>& out = texture ? new_segments_W_ : segments_W_;
  for (size_t i = ink_samples_used_; i < samples.size(); ++i) {
    const Eigen::Vector3d p_W = X_W_base * samples[i].p_base_m;
    if (i == 0 || samples[i].stroke != samples[i - 1].stroke) {
      // A dot where each stroke starts, so a one-sample stroke shows as in paper.png (the
      // stroke's round line cap covers it otherwise). Texture only: a zero-length decor capsule
      // does not render.
      if (texture) out.push_back({p_W, p_W, pen_width_m_});
      continue;
    }
    out.push_back({X_W_base * samples[i - 1].p_base_m, p_W, pen_width_m_});
  }
  ink_samples_used_ = samples.size();
  if (texture) {
    renderer_.paint_ink(world.data(), new_segments_W_);
    new_segments_W_.clear();
  }
}

void RenderObserver::on_tick(const sim::World& world) {
  // Frame k is due at k / fps seconds of sim time.
  if (world.time_s() + 1e-9 < (frames_ + frames_skipped_) / config_.fps) return;
  if (!error_.empty()) {
    ++frames_skipped_;
    return;
  }
  try {
    render_frames(world);
  } catch (const std::exception& e) {
    error_ = e.what();
    ++frames_skipped_;
  }
}

void RenderObserver::render_frames(const sim::World& world) {
  update_ink_segments(world);
  // PNG still k is due at k / png_fps seconds; it reuses the video frame rendered now.
  const bool png_due = config_.png_frames && world.time_s() + 1e-9 >= png_frames_ / config_.png_fps;
  for (const auto& camera : config_.cameras) {
    // render() returns a new image each time: the writer owns it from here.
    writer_.add(camera, renderer_.render(world.data(), camera, segments_W_),
                png_due ? frames_dir_ / camera / fmt::format("frame_{:06d}.png", png_frames_)
                        : std::filesystem::path{});
  }
  if (png_due) ++png_frames_;
  ++frames_;
}

void RenderObserver::close() {
  try {
    writer_.close();  // every queued frame written (rethrows a failed write)
    recorder_.close();
  } catch (const std::exception& e) {
    if (error_.empty()) error_ = e.what();
  }
  if (!error_.empty()) throw std::runtime_error(error_);
}

std::filesystem::path RenderObserver::video_path(const std::string& camera) const {
  return recorder_.video_path(camera);
}

}  // namespace testbed::runner
