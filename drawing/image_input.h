#pragma once
// Stage 1 of the drawing pipeline: an image file to a mask of the ink to draw.
#include <filesystem>
#include <opencv2/core.hpp>

namespace testbed::drawing {

// Loads a PNG, JPEG or BMP file as 8-bit grey. Throws std::invalid_argument naming the file
// for a missing file, another format, a header whose size is over max_pixels (read before
// anything is decoded), or a file that does not decode.
cv::Mat load_grey_image(const std::filesystem::path& file, double max_pixels = 40e6);

struct BinarizeOptions {
  int threshold = -1;         // grey level 0..255 below which a pixel is ink; -1: Otsu's threshold
  bool invert = false;        // light lines on a dark ground
  int min_speck_area_px = 0;  // ink blobs smaller than this (8-connected) are removed
};

// The ink mask: CV_8U, 255 where the pen should draw (dark pixels unless inverted), 0 elsewhere.
// Throws std::invalid_argument for an image of one grey level (all white or all black), or
// one with no ink left after speck removal.
cv::Mat binarize(const cv::Mat& grey, const BinarizeOptions& options);

// Removes 8-connected ink blobs of fewer than min_area_px pixels.
cv::Mat remove_specks(const cv::Mat& mask, int min_area_px);

}  // namespace testbed::drawing
