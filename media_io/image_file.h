#pragma once
// Image files through OpenCV's codecs, loaded on first use (media_io/plugin.cc says why).
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

namespace testbed::media_io {

enum class ImageColor {
  kGrey,  // 8-bit, one channel (cv::IMREAD_GRAYSCALE)
  kBgr,   // 8-bit, three channels (cv::IMREAD_COLOR)
  kAsIs,  // as stored, alpha and depth included (cv::IMREAD_UNCHANGED)
};

// The file's extension in lower case, dot included (".png" for "Photo.PNG"): what OpenCV's
// codecs choose an encoder by.
std::string lowercase_extension(const std::filesystem::path& file);

// Decodes the file; empty if it cannot be read or decoded (as cv::imread). Throws
// std::runtime_error only if the plugin cannot be loaded.
cv::Mat read_image(const std::filesystem::path& file, ImageColor color = ImageColor::kBgr);

// Encodes by the file's extension (.png, .jpg, ...); false if the encoder or the file fails
// (as cv::imwrite, which throws cv::Exception for an extension it has no encoder for). 8-bit
// PNGs are written by libpng directly (png_file.h), without loading the plugin.
bool write_image(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace testbed::media_io
