#pragma once
// Video files through OpenCV's FFmpeg backend, loaded on first use (media_io/plugin.cc says why).
#include <filesystem>
#include <opencv2/core.hpp>
#include <string_view>

namespace testbed::media_io {

// One video file being written (cv::VideoWriter). The destructor finalises the file.
class VideoFileWriter {
 public:
  VideoFileWriter() = default;
  ~VideoFileWriter() { release(); }
  VideoFileWriter(const VideoFileWriter&) = delete;
  VideoFileWriter& operator=(const VideoFileWriter&) = delete;
  VideoFileWriter(VideoFileWriter&& other) noexcept;
  VideoFileWriter& operator=(VideoFileWriter&& other) noexcept;

  // `fourcc`: four characters (e.g. "avc1" for H.264). False if FFmpeg cannot open it; throws
  // std::runtime_error if the plugin cannot be loaded or fourcc is not four characters.
  bool open(const std::filesystem::path& file, std::string_view fourcc, double fps,
            cv::Size frame_size);
  bool is_open() const { return writer_ != nullptr; }
  // Appends a frame_size CV_8UC3 BGR frame; ignored if not open (as cv::VideoWriter).
  void write(const cv::Mat& bgr);
  // Writes the container's index (an MP4 is unplayable without it) and closes. Idempotent.
  void release();

 private:
  void* writer_ = nullptr;
};

// One video file being decoded (cv::VideoCapture), frame by frame.
class VideoFileReader {
 public:
  explicit VideoFileReader(const std::filesystem::path& file);
  ~VideoFileReader();
  VideoFileReader(const VideoFileReader&) = delete;
  VideoFileReader& operator=(const VideoFileReader&) = delete;

  bool is_open() const { return reader_ != nullptr; }
  // The next frame as CV_8UC3 BGR; false at the end or if not open.
  bool read(cv::Mat& bgr);

 private:
  void* reader_ = nullptr;
};

}  // namespace testbed::media_io
