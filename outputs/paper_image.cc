#include "outputs/paper_image.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "media_io/image_file.h"
#include "outputs/write_error.h"

namespace testbed::outputs {

cv::Point2d paper_to_pixel(const PaperGeometry& paper, const Eigen::Vector2d& p_paper_m,
                           double px_per_mm) {
  const double px_per_m = px_per_mm * 1000.0;
  return {(p_paper_m.x() + paper.width_m / 2.0) * px_per_m,
          (paper.height_m / 2.0 - p_paper_m.y()) * px_per_m};
}

cv::Mat draw_paper(const PaperGeometry& paper, const std::vector<Stroke>& strokes,
                   const PaperImageStyle& style) {
  const int width = static_cast<int>(std::lround(paper.width_m * 1000.0 * style.px_per_mm));
  const int height = static_cast<int>(std::lround(paper.height_m * 1000.0 * style.px_per_mm));
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::rectangle(image, {0, 0}, {width - 1, height - 1}, cv::Scalar(200, 200, 200), 1);

  // Drawn in sub-pixel precision (shift bits) so the image is to scale, not rounded to pixels.
  constexpr int kShift = 4;
  constexpr double kOne = 1 << kShift;
  const int thickness =
      std::max(1, static_cast<int>(std::lround(style.pen_width_mm * style.px_per_mm)));
  const cv::Scalar ink(90, 30, 10);  // dark blue in BGR
  for (const Stroke& stroke : strokes) {
    std::vector<cv::Point> pts;
    for (const auto& p : stroke) {
      const cv::Point2d px = paper_to_pixel(paper, p, style.px_per_mm);
      pts.emplace_back(static_cast<int>(std::lround(px.x * kOne)),
                       static_cast<int>(std::lround(px.y * kOne)));
    }
    if (pts.size() == 1) {
      cv::circle(image, pts[0], static_cast<int>(thickness * kOne / 2), ink, cv::FILLED,
                 cv::LINE_AA, kShift);
    } else if (pts.size() > 1) {
      cv::polylines(image, pts, false, ink, thickness, cv::LINE_AA, kShift);
    }
  }

  // Scale bar: bottom left, ticks every 10 mm.
  const double px_per_mm = style.px_per_mm;
  const cv::Point origin(static_cast<int>(10 * px_per_mm),
                         height - static_cast<int>(10 * px_per_mm));
  const int bar_px = static_cast<int>(std::lround(style.scale_bar_mm * px_per_mm));
  const cv::Scalar black(0, 0, 0);
  cv::line(image, origin, origin + cv::Point(bar_px, 0), black, 2);
  for (int mm = 0; mm <= static_cast<int>(style.scale_bar_mm); mm += 10) {
    const int x = origin.x + static_cast<int>(std::lround(mm * px_per_mm));
    cv::line(image, {x, origin.y}, {x, origin.y - static_cast<int>(2 * px_per_mm)}, black, 2);
  }
  cv::putText(image, fmt::format("{:g} mm", style.scale_bar_mm),
              origin + cv::Point(bar_px + static_cast<int>(3 * px_per_mm), 0),
              cv::FONT_HERSHEY_SIMPLEX, 0.6, black, 1, cv::LINE_AA);
  if (!style.title.empty()) {
    cv::putText(image, style.title,
                {static_cast<int>(10 * px_per_mm), static_cast<int>(8 * px_per_mm)},
                cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(80, 80, 80), 1, cv::LINE_AA);
  }
  return image;
}

void write_png(const std::filesystem::path& file, const cv::Mat& image) {
  errno = 0;
  if (!media_io::write_image(file, image)) {
    // errno as the failed write or rename left it (ENOSPC, EACCES, ENOENT); none for an image
    // the encoder refused.
    const int err = errno;
    throw WriteError(
        err != 0 ? fmt::format("{}: cannot write PNG: {}", file.string(), std::strerror(err))
                 : fmt::format("{}: cannot write PNG", file.string()));
  }
}

}  // namespace testbed::outputs
