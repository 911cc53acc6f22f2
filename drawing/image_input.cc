#include "drawing/image_input.h"

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "media_io/image_file.h"
#include "media_io/image_header.h"

namespace testbed::drawing {

cv::Mat load_grey_image(const std::filesystem::path& file, double max_pixels) {
  const std::string ext = media_io::lowercase_extension(file);
  if (ext != ".png" && ext != ".jpg" && ext != ".jpeg" && ext != ".bmp") {
    throw std::invalid_argument(
        fmt::format("image {}: '{}' is not a PNG, JPEG or BMP file name", file.string(), ext));
  }
  if (!std::filesystem::is_regular_file(file)) {
    throw std::invalid_argument(fmt::format("image {}: no such file", file.string()));
  }
  // The size from the header first: a decoder given a header that claims 2^30 pixels allocates
  // them (or throws), and a 20000 x 20000 image takes minutes and gigabytes to plan.
  const std::optional<media_io::ImageSize> size = media_io::image_size(file);
  if (!size) {
    throw std::invalid_argument(
        fmt::format("image {}: not a readable {} image (no image size in its header)",
                    file.string(), ext.substr(1)));
  }
  if (size->pixels() > max_pixels) {
    throw std::invalid_argument(fmt::format(
        "image {}: {} x {} pixels ({:.1f} megapixels) is over the limit of {:.1f} megapixels "
        "(task.image.max_megapixels)",
        file.string(), size->width_px, size->height_px, size->pixels() / 1e6, max_pixels / 1e6));
  }
  cv::Mat grey = media_io::read_image(file, media_io::ImageColor::kGrey);
  if (grey.empty()) {
    throw std::invalid_argument(
        fmt::format("image {}: not a readable {} image", file.string(), ext.substr(1)));
  }
  return grey;
}

cv::Mat remove_specks(const cv::Mat& mask, int min_area_px) {
  if (min_area_px <= 1) return mask.clone();
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<unsigned char> keep(static_cast<size_t>(n), 0);
  for (int i = 1; i < n; ++i)
    keep[static_cast<size_t>(i)] = stats.at<int>(i, cv::CC_STAT_AREA) >= min_area_px;
  cv::Mat out = cv::Mat::zeros(mask.size(), CV_8U);
  for (int r = 0; r < mask.rows; ++r) {
    const int* l = labels.ptr<int>(r);
    unsigned char* o = out.ptr<unsigned char>(r);
    for (int c = 0; c < mask.cols; ++c) o[c] = keep[static_cast<size_t>(l[c])] ? 255 : 0;
  }
  return out;
}

cv::Mat binarize(const cv::Mat& grey, const BinarizeOptions& options) {
  if (grey.empty() || grey.type() != CV_8U) {
    throw std::invalid_argument("binarize: needs a non-empty 8-bit grey image");
  }
  double lo = 0, hi = 0;
  cv::minMaxLoc(grey, &lo, &hi);
  if (lo == hi) {
    throw std::invalid_argument(
        fmt::format("the image is one grey level ({}: all {}): nothing to draw", lo,
                    lo > 127 ? "white" : "black"));
  }
  cv::Mat mask;
  // Ink is dark: THRESH_BINARY_INV marks pixels at or below the threshold.
  const int type = options.invert ? cv::THRESH_BINARY : cv::THRESH_BINARY_INV;
  if (options.threshold < 0) {
    cv::threshold(grey, mask, 0, 255, type | cv::THRESH_OTSU);
  } else {
    cv::threshold(grey, mask, options.threshold, 255, type);
  }
  mask = remove_specks(mask, options.min_speck_area_px);
  const int ink = cv::countNonZero(mask);
  if (ink == 0) {
    throw std::invalid_argument("the image has no ink left after thresholding and speck removal");
  }
  if (ink == mask.rows * mask.cols) {
    throw std::invalid_argument("the whole image is ink: nothing to tell lines from the ground");
  }
  return mask;
}

}  // namespace testbed::drawing
