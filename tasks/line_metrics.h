#pragma once
// Measures drawn lines from the ink alone (paper frame, metres): a total-least-squares line per
// stroke, its length (extent along the line), straightness (largest distance from the fitted
// line), and for two lines their spacing and the angle between them.
#include <Eigen/Core>
#include <vector>

#include "outputs/paper_image.h"

namespace testbed::tasks {

struct LineFit {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  // unit, from the first ink to the last
  double length_m = 0.0;
  double straightness_m = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero(), last = Eigen::Vector2d::Zero();
  long samples = 0;
};

// Needs >= 2 points; throws std::invalid_argument otherwise.
LineFit fit_line(const std::vector<Eigen::Vector2d>& points);

struct TwoLinesMetrics {
  int strokes = 0;             // strokes in the ink (2 when each line is one stroke)
  LineFit line1, line2;        // the two longest strokes, in drawing order
  double spacing_m = 0.0;      // mean distance of each line's centroid from the other line
  double angle_deg = 0.0;      // between the two directions
  double start_error_m = 0.0;  // first ink of line 1 from the taught start point
  double end_error_m = 0.0;    // last ink of line 2 from the taught end point
};

// Throws std::invalid_argument when the ink has fewer than two strokes of >= 2 points.
TwoLinesMetrics measure_two_lines(const std::vector<outputs::Stroke>& strokes,
                                  const Eigen::Vector2d& taught_start,
                                  const Eigen::Vector2d& taught_end);

}  // namespace testbed::tasks
