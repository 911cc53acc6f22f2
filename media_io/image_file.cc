#include "media_io/image_file.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "media_io/plugin_loader.h"
#include "media_io/png_file.h"

namespace testbed::media_io {
namespace {

// cv::ImreadModes' values, which are part of OpenCV's stable API (imgcodecs.hpp is not included
// here, so that nothing in this target can call the codecs without the plugin).
int imread_flags(ImageColor color) {
  switch (color) {
    case ImageColor::kGrey:
      return 0;  // cv::IMREAD_GRAYSCALE
    case ImageColor::kBgr:
      return 1;  // cv::IMREAD_COLOR
    case ImageColor::kAsIs:
      return -1;  // cv::IMREAD_UNCHANGED
  }
  return 1;
}

}  // namespace

std::string lowercase_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

cv::Mat read_image(const std::filesystem::path& file, ImageColor color) {
  return plugin_api().read_image(file.string(), imread_flags(color));
}

bool write_image(const std::filesystem::path& file, const cv::Mat& image) {
  const std::string ext = lowercase_extension(file);
  // PNG without the plugin (png_file.h says why); other formats and depths through OpenCV.
  if (ext == ".png" && png_writable(image)) return write_png_file(file, image);
  return plugin_api().write_image(file.string(), image);
}

}  // namespace testbed::media_io
