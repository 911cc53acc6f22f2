#include "media_io/video_file.h"

#include <fmt/format.h>

#include <stdexcept>
#include <utility>

#include "media_io/plugin_loader.h"

namespace testbed::media_io {

VideoFileWriter::VideoFileWriter(VideoFileWriter&& other) noexcept
    : writer_(std::exchange(other.writer_, nullptr)) {}

VideoFileWriter& VideoFileWriter::operator=(VideoFileWriter&& other) noexcept {
  if (this != &other) {
    release();
    writer_ = std::exchange(other.writer_, nullptr);
  }
  return *this;
}

bool VideoFileWriter::open(const std::filesystem::path& file, std::string_view fourcc, double fps,
                           cv::Size frame_size) {
  if (fourcc.size() != 4) {
    throw std::runtime_error(
        fmt::format("video {}: fourcc '{}' is not four characters", file.string(), fourcc));
  }
  release();
  // cv::VideoWriter::fourcc's packing: the first character in the lowest byte.
  const int code = (fourcc[0] & 255) | ((fourcc[1] & 255) << 8) | ((fourcc[2] & 255) << 16) |
                   ((fourcc[3] & 255) << 24);
  writer_ =
      plugin_api().open_video_writer(file.string(), code, fps, frame_size.width, frame_size.height);
  return writer_ != nullptr;
}

void VideoFileWriter::write(const cv::Mat& bgr) {
  if (writer_ != nullptr) plugin_api().write_video_frame(writer_, bgr);
}

void VideoFileWriter::release() {
  if (writer_ != nullptr) plugin_api().close_video_writer(std::exchange(writer_, nullptr));
}

VideoFileReader::VideoFileReader(const std::filesystem::path& file)
    : reader_(plugin_api().open_video_reader(file.string())) {}

VideoFileReader::~VideoFileReader() {
  if (reader_ != nullptr) plugin_api().close_video_reader(reader_);
}

bool VideoFileReader::read(cv::Mat& bgr) {
  return reader_ != nullptr && plugin_api().read_video_frame(reader_, bgr);
}

}  // namespace testbed::media_io
