#pragma once
// Morphological thinning (cv::ximgproc::thinning), loaded on first use (media_io/plugin.cc).
#include <opencv2/core.hpp>

namespace testbed::media_io {

enum class ThinningMethod { kZhangSuen, kGuoHall };

// One-pixel-wide skeleton of a CV_8U 0/255 mask, as cv::ximgproc::thinning computes it.
cv::Mat thin(const cv::Mat& mask, ThinningMethod method);

}  // namespace testbed::media_io
