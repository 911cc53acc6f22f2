#pragma once
// The table of functions libtestbed_media_io.so exports, shared by the plugin and its loader.
// Both are built from this tree with the same compiler and the same OpenCV, so C++ types cross
// the boundary; kAbiVersion, sizeof(Api) and OpenCV's version catch a plugin left over from
// another build (bump kAbiVersion with any change to Api).
#include <opencv2/core.hpp>
#include <string>

namespace testbed::media_io::plugin {

inline constexpr int kAbiVersion = 1;

struct Api {
  int abi_version;
  unsigned long api_size;
  const char* opencv_version;  // CV_VERSION the plugin was built with (cv::Mat's layout)
  // cv::imread; empty if the file cannot be read or decoded.
  cv::Mat (*read_image)(const std::string& file, int imread_flags);
  // cv::imwrite; false if the encoder or the file fails.
  bool (*write_image)(const std::string& file, const cv::Mat& image);
  // cv::VideoWriter on the FFmpeg backend; null if it cannot be opened.
  void* (*open_video_writer)(const std::string& file, int fourcc, double fps, int width,
                             int height);
  void (*write_video_frame)(void* writer, const cv::Mat& bgr);
  void (*close_video_writer)(void* writer);
  // cv::VideoCapture on the FFmpeg backend; null if it cannot be opened.
  void* (*open_video_reader)(const std::string& file);
  bool (*read_video_frame)(void* reader, cv::Mat& bgr);
  void (*close_video_reader)(void* reader);
  // cv::ximgproc::thinning; method 0 = Zhang-Suen, 1 = Guo-Hall.
  void (*thinning)(const cv::Mat& mask, cv::Mat& skeleton, int method);
};

}  // namespace testbed::media_io::plugin

extern "C" const testbed::media_io::plugin::Api* testbed_media_io_api();
