// libtestbed_media_io.so: OpenCV's image codecs, FFmpeg video and ximgproc behind plugin_api.h.
// These three libraries bring about 240 shared libraries with them (GDAL, GDCM, GStreamer,
// FFmpeg), whose symbol binding costs every process linking them about 0.25 s at start-up; as a
// plugin they are loaded by the first process that reads or writes an image or a video, and
// only then.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/ximgproc.hpp>

#include <memory>

#include "media_io/h264_writer.h"
#include "media_io/plugin_api.h"

namespace testbed::media_io::plugin {
namespace {

// cv::Exception (a header over OpenCV's own pixel limit, a corrupt stream, a full disk in an
// encoder) becomes the empty image or false the API promises: it must not reach the caller as
// an exception from a plugin it does not know the types of.
cv::Mat read_image(const std::string& file, int imread_flags) {
  try {
    return cv::imread(file, imread_flags);
  } catch (const cv::Exception&) {
    return {};
  }
}

bool write_image(const std::string& file, const cv::Mat& image) {
  try {
    return cv::imwrite(file, image);
  } catch (const cv::Exception&) {
    return false;
  }
}

// H.264 ('avc1') through our libavcodec writer (h264_writer.h says why); other codes through
// cv::VideoWriter; the handle holds whichever was opened.
struct VideoWriterHandle {
  std::unique_ptr<H264Writer> h264;
  std::unique_ptr<cv::VideoWriter> opencv;
};

void* open_video_writer(const std::string& file, int fourcc, double fps, int width, int height) {
  auto handle = std::make_unique<VideoWriterHandle>();
  if (fourcc == cv::VideoWriter::fourcc('a', 'v', 'c', '1')) {
    handle->h264 = H264Writer::open(file, fps, width, height);
    if (!handle->h264) return nullptr;
  } else {
    handle->opencv = std::make_unique<cv::VideoWriter>();
    if (!handle->opencv->open(file, cv::CAP_FFMPEG, fourcc, fps, cv::Size(width, height))) {
      return nullptr;
    }
  }
  return handle.release();
}

void write_video_frame(void* writer, const cv::Mat& bgr) {
  auto* handle = static_cast<VideoWriterHandle*>(writer);
  if (handle->h264) {
    handle->h264->write(bgr);
  } else {
    handle->opencv->write(bgr);
  }
}

void close_video_writer(void* writer) {
  delete static_cast<VideoWriterHandle*>(writer);  // each writer's destructor writes the index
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
