#pragma once
// The ink as it would look on the sheet, to scale, with a millimetre scale bar.
#include <Eigen/Core>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace testbed::outputs {

struct PaperGeometry {
  double width_m = 0.297;   // along the paper's x axis
  double height_m = 0.210;  // along the paper's y axis
};

// One stroke: points in the paper frame (origin at the sheet's centre, metres).
using Stroke = std::vector<Eigen::Vector2d>;

struct PaperImageStyle {
  double px_per_mm = 4.0;
  double pen_width_mm = 0.5;
  double scale_bar_mm = 50.0;
  std::string title;
};

cv::Mat draw_paper(const PaperGeometry& paper, const std::vector<Stroke>& strokes,
                   const PaperImageStyle& style);

// Pixel of a paper-frame point in the image draw_paper makes (x right, y down).
cv::Point2d paper_to_pixel(const PaperGeometry& paper, const Eigen::Vector2d& p_paper_m,
                           double px_per_mm);

// Throws outputs::WriteError naming the file (and the system's error, where there is one).
void write_png(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace testbed::outputs
