#pragma once
// Between two strokes drawn one after the other, the pen may stay down when the gap is short
// (under the cutoff, the seed's "cutoff distance") and the straight join lies on ink in the
// image: then the join is part of the picture, and a lift would only cost time.
#include <opencv2/core.hpp>
#include <vector>

#include "drawing/placement.h"
#include "drawing/stroke_tour.h"

namespace testbed::drawing {

// stays_down[k]: the pen stays down from the end of tour[k-1] to the start of tour[k]
// (stays_down[0] is false: the first stroke starts with a pen-down).
std::vector<bool> pen_stays_down(const std::vector<PaperStroke>& strokes, const Tour& tour,
                                 const cv::Mat& ink_mask, const ImagePlacement& placement,
                                 double cutoff_m);

// Whether the straight join from a to b (paper frame, m) lies on ink in the image all along.
bool join_on_ink(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m, const cv::Mat& ink_mask,
                 const ImagePlacement& placement);

}  // namespace testbed::drawing
