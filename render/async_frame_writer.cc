#include "render/async_frame_writer.h"

#include <stdexcept>
#include <utility>

namespace testbed::render {

AsyncFrameWriter::AsyncFrameWriter(VideoRecorder& recorder, PngWriter png_writer,
                                   std::size_t capacity)
    : recorder_(recorder),
      png_writer_(std::move(png_writer)),
      capacity_(capacity > 0 ? capacity : 1) {
  thread_ = std::thread([this] { run(); });
}

AsyncFrameWriter::~AsyncFrameWriter() {
  try {
    close();
  } catch (...) {
    // Reported by close() when the owner calls it; a destructor must not throw.
  }
}

void AsyncFrameWriter::rethrow_error_locked() {
  if (error_) std::rethrow_exception(error_);
}

void AsyncFrameWriter::add(const std::string& camera, cv::Mat bgr, std::filesystem::path png_path) {
  std::unique_lock lock(mutex_);
  rethrow_error_locked();
  if (closed_) throw std::runtime_error("AsyncFrameWriter: add() after close()");
  if (queue_.size() >= capacity_) {
    ++waits_;
    not_full_.wait(lock, [this] { return queue_.size() < capacity_ || error_; });
    rethrow_error_locked();
  }
  queue_.push_back({camera, std::move(bgr), std::move(png_path)});
  if (queue_.size() > max_depth_) max_depth_ = queue_.size();
  not_empty_.notify_one();
}

void AsyncFrameWriter::run() {
  for (;;) {
    Item item;
    {
      std::unique_lock lock(mutex_);
      not_empty_.wait(lock, [this] { return !queue_.empty() || stopping_; });
      if (queue_.empty()) return;  // stopping, everything written
      item = std::move(queue_.front());
      queue_.pop_front();
      not_full_.notify_one();
    }
    try {
      recorder_.add_frame(item.camera, item.bgr);
      if (!item.png_path.empty()) png_writer_(item.png_path, item.bgr);
    } catch (...) {
      std::lock_guard lock(mutex_);
      error_ = std::current_exception();
      queue_.clear();
      not_full_.notify_all();
      return;
    }
  }
}

void AsyncFrameWriter::close() {
  {
    std::lock_guard lock(mutex_);
    if (closed_) {
      rethrow_error_locked();
      return;
    }
    closed_ = true;
    stopping_ = true;
    not_empty_.notify_one();
  }
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  rethrow_error_locked();
}

std::uint64_t AsyncFrameWriter::waits() const {
  std::lock_guard lock(mutex_);
  return waits_;
}

std::size_t AsyncFrameWriter::max_depth() const {
  std::lock_guard lock(mutex_);
  return max_depth_;
}

}  // namespace testbed::render
