#include "drawing/test_drawing.h"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

namespace testbed::drawing {

namespace {
const cv::Scalar kInk(0), kPaper(255);
constexpr int kLine_px = 5;
}  // namespace

cv::Mat make_test_drawing() {
  cv::Mat img(560, 800, CV_8U, kPaper);
  const auto line = [&](cv::Point a, cv::Point b) {
    cv::line(img, a, b, kInk, kLine_px, cv::LINE_8);
  };
  // House: walls, roof, door, window.
  cv::rectangle(img, {80, 300}, {300, 480}, kInk, kLine_px);
  line({60, 310}, {190, 190});
  line({190, 190}, {320, 310});
  cv::rectangle(img, {165, 390}, {215, 480}, kInk, kLine_px);
  cv::rectangle(img, {100, 330}, {145, 370}, kInk, kLine_px);
  // Sun with eight rays.
  const cv::Point sun(640, 120);
  cv::circle(img, sun, 55, kInk, kLine_px);
  for (int k = 0; k < 8; ++k) {
    const double a = k * std::numbers::pi / 4;
    const cv::Point2d u(std::cos(a), std::sin(a));
    line(sun + cv::Point(u * 75), sun + cv::Point(u * 105));
  }
  // Spiral: three turns.
  std::vector<cv::Point> spiral;
  for (int i = 0; i <= 300; ++i) {
    const double a = i * 6 * std::numbers::pi / 300;
    const double r = 8 + 10 * a;
    spiral.emplace_back(static_cast<int>(std::lround(470 + r * std::cos(a))),
                        static_cast<int>(std::lround(330 + r * std::sin(a))));
  }
  cv::polylines(img, spiral, false, kInk, kLine_px);
  // Wave along the bottom right.
  std::vector<cv::Point> wave;
  for (int x = 360; x <= 760; x += 4) {
    wave.emplace_back(x, static_cast<int>(std::lround(510 + 22 * std::sin((x - 360) / 30.0))));
  }
  cv::polylines(img, wave, false, kInk, kLine_px);
  // Five-pointed star.
  std::vector<cv::Point> star;
  for (int k = 0; k < 5; ++k) {
    const double a = -std::numbers::pi / 2 + k * 4 * std::numbers::pi / 5;
    star.emplace_back(static_cast<int>(std::lround(660 + 60 * std::cos(a))),
                      static_cast<int>(std::lround(330 + 60 * std::sin(a))));
  }
  cv::polylines(img, star, true, kInk, kLine_px);
  cv::putText(img, "UR5", {60, 130}, cv::FONT_HERSHEY_SIMPLEX, 3.0, kInk, 9, cv::LINE_8);
  return img;
}

cv::Mat make_random_drawing(int size_px, int strokes, uint32_t seed) {
  cv::Mat img(size_px, size_px, CV_8U, kPaper);
  std::mt19937 rng(seed);
  // Cells of a grid, one stroke each, so strokes never touch (each is its own stroke).
  const int per_side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(strokes))));
  const double cell = static_cast<double>(size_px) / per_side;
  std::vector<int> cells(static_cast<size_t>(per_side * per_side));
  for (size_t i = 0; i < cells.size(); ++i) cells[i] = static_cast<int>(i);
  std::shuffle(cells.begin(), cells.end(), rng);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int thickness = std::max(1, static_cast<int>(cell / 12));
  for (int s = 0; s < strokes && s < static_cast<int>(cells.size()); ++s) {
    const int cx = cells[static_cast<size_t>(s)] % per_side,
              cy = cells[static_cast<size_t>(s)] / per_side;
    const cv::Point2d c((cx + 0.5) * cell, (cy + 0.5) * cell);
    const double r = cell * (0.2 + 0.15 * u(rng));
    if (u(rng) < 0.5) {
      const double a = u(rng) * std::numbers::pi;
      const cv::Point2d d(std::cos(a) * r, std::sin(a) * r);
      cv::line(img, cv::Point(c - d), cv::Point(c + d), kInk, thickness);
    } else {
      const double a0 = u(rng) * 360.0;
      cv::ellipse(img, cv::Point(c), cv::Size(static_cast<int>(r), static_cast<int>(r)), 0, a0,
                  a0 + 90 + 180 * u(rng), kInk, thickness);
    }
  }
  return img;
}

}  // namespace testbed::drawing
