#pragma once
// Stage 2: the ink mask thinned to one-pixel lines.
#include <opencv2/core.hpp>
#include <string>

#include "media_io/thinning.h"

namespace testbed::drawing {

using Thinning = media_io::ThinningMethod;
Thinning thinning_from_name(const std::string& name);  // zhang_suen | guo_hall

// One-pixel skeleton of a 0/255 mask (cv::ximgproc::thinning), cleaned to be 8-connected
// without redundant corner pixels: every skeleton pixel then has 1 (end), 2 (line) or 3+
// (junction) skeleton neighbours, which the graph of stage 3 reads directly.
cv::Mat skeletonize(const cv::Mat& mask, Thinning method);

// Number of skeleton (non-zero) pixels among the 8 neighbours of (row, col).
int skeleton_neighbours(const cv::Mat& skeleton, int row, int col);

}  // namespace testbed::drawing
