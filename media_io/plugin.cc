// libtestbed_media_io.so: OpenCV's image codecs, FFmpeg video and ximgproc behind plugin_api.h.
// These three libraries bring about 240 shared libraries with them (GDAL, GDCM, GStreamer,
// FFmpeg), whose symbol binding costs every process linking them about 0.25 s at start-up; as a
// plugin they are loaded by the first process that reads or writes an image or a video, and
// only then.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/ximgproc.hpp>

#include "media_io/plugin_api.h"

namespace testbed::media_io::plugin {
namespace {

cv::Mat read_image(const std::string& file, int imread_flags) {
  return cv::imread(file, imread_flags);
}

bool write_image(const std::string& file, const cv::Mat& image) { return cv::imwrite(file, image); }

void* open_video_writer(const std::string& file, int fourcc, double fps, int width, int height) {
  auto writer = std::make_unique<cv::VideoWriter>();
  if (!writer->open(file, cv::CAP_FFMPEG, fourcc, fps, cv::Size(width, height))) return nullptr;
  return writer.release();
}

void write_video_frame(void* writer, const cv::Mat& bgr) {
  static_cast<cv::VideoWriter*>(writer)->write(bgr);
}

void close_video_writer(void* writer) {
  delete static_cast<cv::VideoWriter*>(writer);  // release(): writes the MP4's index
}

void* open_video_reader(const std::string& file) {
  auto reader = std::make_unique<cv::VideoCapture>(file, cv::CAP_FFMPEG);
  if (!reader->isOpened()) return nullptr;
  return reader.release();
}

bool read_video_frame(void* reader, cv::Mat& bgr) {
  return static_cast<cv::VideoCapture*>(reader)->read(bgr);
}

void close_video_reader(void* reader) { delete static_cast<cv::VideoCapture*>(reader); }

void thinning(const cv::Mat& mask, cv::Mat& skeleton, int method) {
  cv::ximgproc::thinning(
      mask, skeleton,
      method == 0 ? cv::ximgproc::THINNING_ZHANGSUEN : cv::ximgproc::THINNING_GUOHALL);
}

constexpr Api kApi{kAbiVersion,       sizeof(Api),       CV_VERSION,         read_image,
                   write_image,       open_video_writer, write_video_frame,  close_video_writer,
                   open_video_reader, read_video_frame,  close_video_reader, thinning};

}  // namespace
}  // namespace testbed::media_io::plugin

extern "C" __attribute__((visibility("default"))) const testbed::media_io::plugin::Api*
testbed_media_io_api() {
  return &testbed::media_io::plugin::kApi;
}
