#include "app/render_observer.h"

namespace testbed::app {

RenderObserver::RenderObserver(const sim::World& world, const scenario::RenderConfig& config,
                               const std::filesystem::path& out_dir,
                               const tasks::InkRecorder* ink, double pen_width_m)
    : config_(config),
      renderer_(world.model(), config.width_px, config.height_px),
      recorder_(out_dir, config.cameras, config.fps, config.width_px, config.height_px,
                config.png_frames),
      ink_(ink),
      pen_width_m_(pen_width_m) {}

void RenderObserver::update_ink_segments(const sim::World& world) {
  if (!ink_) return;
  const auto& samples = ink_->samples();
  if (samples.size() == ink_samples_used_) return;
  const Eigen::Isometry3d X_W_base = world.site_pose_W("base");
  for (size_t i = std::max<size_t>(ink_samples_used_, 1); i < samples.size(); ++i) {
    if (samples[i].stroke != samples[i - 1].stroke) continue;
    segments_W_.push_back({X_W_base * samples[i - 1].p_base_m, X_W_base * samples[i].p_base_m,
                           pen_width_m_});
  }
  ink_samples_used_ = samples.size();
}

void RenderObserver::on_tick(const sim::World& world) {
  // Frame k is due at k / fps seconds of sim time.
  if (world.time_s() + 1e-9 < frames_ / config_.fps) return;
  update_ink_segments(world);
  for (const auto& camera : config_.cameras) {
    recorder_.add_frame(camera, renderer_.render(world.data(), camera, segments_W_));
  }
  ++frames_;
}

void RenderObserver::close() { recorder_.close(); }

std::filesystem::path RenderObserver::video_path(const std::string& camera) const {
  return recorder_.video_path(camera);
}

}  // namespace testbed::app
