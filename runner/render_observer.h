#pragma once
// Offscreen renders of a sim run: after each tick, when the next frame is due (fps of the
// scenario, in sim time), renders every camera with the ink drawn so far and hands the frames
// to the video recorder (MP4 + PNG frames). Sim only: it reads the MuJoCo world. The ink goes
// into the paper's texture when the model has one (new samples painted once, so a frame costs
// the same at any ink length), else it is redrawn as decor geoms every frame. Encoding (H.264,
// PNG) runs on the frame writer's thread, so the loop only renders and reads back.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/async_frame_writer.h"
#include "render/offscreen_renderer.h"
#include "render/video_recorder.h"
#include "scenario/scenario.h"
#include "sim/world.h"
#include "tool/ink_recorder.h"

namespace testbed::runner {

class RenderObserver {
 public:
  RenderObserver(const sim::World& world, const scenario::RenderConfig& config,
                 const std::filesystem::path& out_dir, const tool::InkRecorder* ink,
                 double pen_width_m);
  // A failed render or write (a full disk, a removed folder) is not fatal to the run: it is
  // kept (error()), rendering stops there, and every frame due after it is counted as skipped.
  void on_tick(const sim::World& world);
  // on_tick as a world observer (a virtual controller's), for callers that name no sim type.
  std::function<void(const sim::World&)> as_tick_observer() {
    return [this](const sim::World& world) { on_tick(world); };
  }
  // Writes out the queued frames and finalises the videos; throws the first failure.
  void close();
  const std::string& error() const { return error_; }
  int frames_skipped() const { return frames_skipped_; }
  int frames() const { return frames_; }
  int png_frames() const { return png_frames_; }
  const std::vector<std::string>& cameras() const { return config_.cameras; }
  std::filesystem::path video_path(const std::string& camera) const;
  // How often the loop waited for the frame writer (0: encoding kept up), and its deepest queue.
  std::uint64_t writer_waits() const { return writer_.waits(); }
  std::size_t writer_max_depth() const { return writer_.max_depth(); }

 private:
  void update_ink_segments(const sim::World& world);
  void render_frames(const sim::World& world);

  scenario::RenderConfig config_;
  render::OffscreenRenderer renderer_;
  render::VideoRecorder recorder_;
  // After the recorder: destroyed first, so its thread has finished with the recorder.
  render::AsyncFrameWriter writer_;
  const tool::InkRecorder* ink_;
  double pen_width_m_;
  // All ink so far, for a renderer without an ink texture (drawn as geoms every frame).
  std::vector<render::InkSegment> segments_W_;
  // Ink not yet painted into the renderer's ink texture (reused buffer).
  std::vector<render::InkSegment> new_segments_W_;
  size_t ink_samples_used_ = 0;
  int frames_ = 0;
  int png_frames_ = 0;
  int frames_skipped_ = 0;
  std::string error_;
  std::filesystem::path frames_dir_;
};

}  // namespace testbed::runner
