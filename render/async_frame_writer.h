#pragma once
// Encodes and writes rendered frames on a thread of its own, so the loop that renders them does
// not wait for H.264 or PNG compression: a bounded FIFO between the two. The loop waits only when
// the writer has fallen `capacity` frames behind, and no frame is ever dropped (a report's video
// has every frame). Frames of one camera are written in the order they were added.
//
// A write that fails (a full disk, a bad path) stops the writer; the error is rethrown on the
// loop's thread by the next add() or by close(), so nothing fails silently.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <thread>

#include "render/video_recorder.h"

namespace testbed::render {

class AsyncFrameWriter {
 public:
  using PngWriter = std::function<void(const std::filesystem::path&, const cv::Mat&)>;
  // `recorder` must outlive this writer; `png_writer` writes one still (e.g. outputs::write_png).
  AsyncFrameWriter(VideoRecorder& recorder, PngWriter png_writer, std::size_t capacity = 32);
  ~AsyncFrameWriter();  // close(), errors swallowed (a destructor must not throw)

  AsyncFrameWriter(const AsyncFrameWriter&) = delete;
  AsyncFrameWriter& operator=(const AsyncFrameWriter&) = delete;

  // Queues `bgr` (the writer owns it from here: pass a frame nobody writes to again) for the
  // camera's video, and as a PNG still at `png_path` unless that is empty.
  void add(const std::string& camera, cv::Mat bgr, std::filesystem::path png_path = {});
  // Writes what is queued, stops the thread and finalises the videos. Idempotent.
  void close();

  // How often add() had to wait for room, and the deepest the queue got: the figures that say
  // whether the writer keeps up (render_bench, the run's metrics).
  std::uint64_t waits() const;
  std::size_t max_depth() const;

 private:
  struct Item {
    std::string camera;
    cv::Mat bgr;
    std::filesystem::path png_path;
  };
  void run();
  void rethrow_error_locked();

  VideoRecorder& recorder_;
  PngWriter png_writer_;
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable not_empty_, not_full_;
  std::deque<Item> queue_;
  bool stopping_ = false;
  bool closed_ = false;
  std::exception_ptr error_;
  std::uint64_t waits_ = 0;
  std::size_t max_depth_ = 0;
  std::thread thread_;
};

}  // namespace testbed::render
