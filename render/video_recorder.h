#pragma once

#include <filesystem>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "media_io/video_file.h"

namespace testbed::render {

// Records one H.264 MP4 per camera (<out_dir>/<camera>.mp4) and optionally every frame as PNG
// (<out_dir>/frames/<camera>/frame_000123.png, numbered from 0).
//
// An MP4 is only playable once its index is written, which happens in close(). close() runs from
// the destructor too, so unwinding after an exception still leaves playable files; a Ctrl-C
// handler should set a flag that makes the main loop call close() (close() is not
// async-signal-safe, so do not call it from the signal handler itself).
class VideoRecorder {
 public:
  // Creates out_dir (and the PNG folders) and opens one writer per camera. Camera names become
  // file names, so they must be non-empty and contain no '/'. Throws std::runtime_error if a
  // writer cannot be opened (the message names the path and fourcc).
  VideoRecorder(std::filesystem::path out_dir, const std::vector<std::string>& camera_names,
                double fps, int width, int height, bool write_png_frames);
  ~VideoRecorder();

  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;
  VideoRecorder(VideoRecorder&&) = delete;
  VideoRecorder& operator=(VideoRecorder&&) = delete;

  // Appends a width x height CV_8UC3 BGR frame to the camera's video (and PNG folder).
  // Throws for an unknown camera, a wrong size/type, a failed PNG write, or after close().
  void add_frame(const std::string& camera, const cv::Mat& bgr);

  // Finalises every MP4. Idempotent.
  void close();

  bool is_open() const { return open_; }
  int frames_written(const std::string& camera) const;
  std::filesystem::path video_path(const std::string& camera) const;
  std::filesystem::path frames_dir(const std::string& camera) const;

 private:
  struct Stream {
    media_io::VideoFileWriter writer;
    int frames = 0;
  };
  [[noreturn]] void throw_unknown_camera(const std::string& camera) const;

  std::filesystem::path out_dir_;
  int width_;
  int height_;
  bool write_png_frames_;
  bool open_ = false;
  std::map<std::string, Stream> streams_;
};

}  // namespace testbed::render
