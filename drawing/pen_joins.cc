#include "drawing/pen_joins.h"

#include <cmath>

namespace testbed::drawing {

bool join_on_ink(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m, const cv::Mat& ink_mask,
                 const ImagePlacement& placement) {
  const cv::Point2d a = placement.to_pixel(a_m), b = placement.to_pixel(b_m);
  // Samples every half pixel, so no pixel along the join is skipped.
  const int steps = std::max(1, static_cast<int>(std::ceil(2.0 * cv::norm(b - a))));
  for (int i = 0; i <= steps; ++i) {
    const cv::Point2d p = a + (b - a) * (static_cast<double>(i) / steps);
    const int c = static_cast<int>(std::lround(p.x)), r = static_cast<int>(std::lround(p.y));
    if (c < 0 || r < 0 || c >= ink_mask.cols || r >= ink_mask.rows) return false;
    if (ink_mask.at<unsigned char>(r, c) == 0) return false;
  }
  return true;
}

std::vector<bool> pen_stays_down(const std::vector<PaperStroke>& strokes, const Tour& tour,
                                 const cv::Mat& ink_mask, const ImagePlacement& placement,
                                 double cutoff_m) {
  std::vector<bool> down(tour.size(), false);
  for (size_t k = 1; k < tour.size(); ++k) {
    const PaperStroke& prev = strokes[static_cast<size_t>(tour[k - 1].stroke)];
    const PaperStroke& next = strokes[static_cast<size_t>(tour[k].stroke)];
    const Eigen::Vector2d& from = tour[k - 1].reversed ? prev.front() : prev.back();
    const Eigen::Vector2d& to = tour[k].reversed ? next.back() : next.front();
    down[k] = (to - from).norm() < cutoff_m && join_on_ink(from, to, ink_mask, placement);
  }
  return down;
}

}  // namespace testbed::drawing
