#include "drawing/placement.h"

#include <fmt/format.h>

#include <stdexcept>

namespace testbed::drawing {

Eigen::Vector2d ImagePlacement::to_paper(const cv::Point2d& p_px) const {
  // Pixel centres: column c spans [c - 0.5, c + 0.5]; the image centre is at (w-1)/2, (h-1)/2.
  const double s = metres_per_px();
  return center_on_paper_m + Eigen::Vector2d((p_px.x - (image_px.width - 1) / 2.0) * s,
                                             -(p_px.y - (image_px.height - 1) / 2.0) * s);
}

cv::Point2d ImagePlacement::to_pixel(const Eigen::Vector2d& p_paper_m) const {
  const double s = metres_per_px();
  const Eigen::Vector2d d = p_paper_m - center_on_paper_m;
  return {d.x() / s + (image_px.width - 1) / 2.0, -d.y() / s + (image_px.height - 1) / 2.0};
}

std::vector<PaperStroke> place_on_paper(const std::vector<PixelStroke>& strokes,
                                        const ImagePlacement& placement) {
  std::vector<PaperStroke> out;
  out.reserve(strokes.size());
  for (const PixelStroke& s : strokes) {
    PaperStroke p;
    p.reserve(s.size());
    for (const cv::Point2d& q : s) p.push_back(placement.to_paper(q));
    out.push_back(std::move(p));
  }
  return out;
}

void check_on_sheet(const ImagePlacement& placement, const Eigen::Vector2d& sheet_m) {
  const Eigen::Vector2d half_image(placement.width_m / 2, placement.height_m() / 2);
  const Eigen::Vector2d lo = placement.center_on_paper_m - half_image;
  const Eigen::Vector2d hi = placement.center_on_paper_m + half_image;
  const Eigen::Vector2d half_sheet = sheet_m / 2;
  const double over = std::max({-half_sheet.x() - lo.x(), hi.x() - half_sheet.x(),
                                -half_sheet.y() - lo.y(), hi.y() - half_sheet.y()});
  if (over > 1e-12) {
    throw std::invalid_argument(fmt::format(
        "the image ({:.0f} x {:.0f} mm centred at ({:.0f}, {:.0f}) mm) leaves the {:.0f} x {:.0f} "
        "mm sheet by {:.1f} mm",
        placement.width_m * 1e3, placement.height_m() * 1e3, placement.center_on_paper_m.x() * 1e3,
        placement.center_on_paper_m.y() * 1e3, sheet_m.x() * 1e3, sheet_m.y() * 1e3, over * 1e3));
  }
}

}  // namespace testbed::drawing
