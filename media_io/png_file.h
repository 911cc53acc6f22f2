#pragma once
// PNG writing through libpng, without the plugin: the run report's plots and paper.png are
// written by every run, headless ones too, and loading OpenCV's codecs for them cost each run
// ~0.3 s (media_io/plugin.cc). cv::imwrite's PNG encoder is libpng too; this sets the same
// fast parameters (zlib level 1, RLE, the Sub filter), so files decode to the same pixels.
#include <filesystem>
#include <opencv2/core.hpp>

namespace testbed::media_io {

// 8-bit images with 1 (grey), 3 (BGR) or 4 (BGRA) channels.
bool png_writable(const cv::Mat& image);

// Writes `image` (png_writable) as an 8-bit PNG, through a temporary file renamed into place;
// false if it cannot be written, leaving no partial file behind.
bool write_png_file(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace testbed::media_io
