#pragma once
// Stage 5: image pixels to the paper frame (origin at the sheet's centre, x along the sheet,
// y up the image, metres), keeping the aspect ratio.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "drawing/strokes.h"

namespace testbed::drawing {

using PaperStroke = std::vector<Eigen::Vector2d>;  // paper frame, m

struct ImagePlacement {
  cv::Size image_px;
  double width_m = 0.1;                         // the image's full width on the paper
  Eigen::Vector2d center_on_paper_m{0.0, 0.0};  // where the image's centre lands
  double metres_per_px() const { return width_m / image_px.width; }
  double height_m() const { return metres_per_px() * image_px.height; }
  Eigen::Vector2d to_paper(const cv::Point2d& p_px) const;
  cv::Point2d to_pixel(const Eigen::Vector2d& p_paper_m) const;
};

std::vector<PaperStroke> place_on_paper(const std::vector<PixelStroke>& strokes,
                                        const ImagePlacement& placement);

// Throws std::invalid_argument when the image's rectangle leaves the sheet (sheet_m: its size
// along paper x and y), naming by how much.
void check_on_sheet(const ImagePlacement& placement, const Eigen::Vector2d& sheet_m);

}  // namespace testbed::drawing
