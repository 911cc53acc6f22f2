#pragma once
// H.264 in MP4 through libavcodec/libavformat, inside the plugin. cv::VideoWriter runs x264 at
// its `medium` preset with three threads of its own and offers no way to choose (perf: 25 % of
// the demo's CPU, competing with llvmpipe for two cores); this writer asks for `veryfast` and
// one thread, at x264's default quality (CRF 23).
#include <memory>
#include <opencv2/core.hpp>
#include <string>

struct AVFormatContext;
struct AVCodecContext;
struct AVStream;
struct AVFrame;
struct AVPacket;
struct SwsContext;

namespace testbed::media_io::plugin {

class H264Writer {
 public:
  // Null if the file or the encoder cannot be opened.
  static std::unique_ptr<H264Writer> open(const std::string& file, double fps, int width,
                                          int height);
  ~H264Writer();  // flushes the encoder and writes the MP4's index
  H264Writer(const H264Writer&) = delete;
  H264Writer& operator=(const H264Writer&) = delete;

  // A width x height CV_8UC3 BGR frame; others are ignored (as cv::VideoWriter does).
  void write(const cv::Mat& bgr);

 private:
  H264Writer() = default;
  void drain();

  AVFormatContext* format_ = nullptr;
  AVCodecContext* encoder_ = nullptr;
  AVStream* stream_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  SwsContext* bgr_to_yuv_ = nullptr;
  bool header_written_ = false;
  long next_pts_ = 0;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace testbed::media_io::plugin
