// Stage 4: branches into strokes (straight through junctions), smoothing and simplification.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "drawing/skeleton.h"
#include "drawing/strokes.h"

namespace testbed::drawing {
namespace {

std::vector<PixelStroke> strokes_of(const cv::Mat& mask) {
  SkeletonGraph g = build_skeleton_graph(skeletonize(mask, Thinning::kZhangSuen));
  prune_spurs(g, 6.0);
  return strokes_from_graph(g, {});
}

TEST(StrokesFromGraph, ACrossIsTwoStraightStrokes) {
  cv::Mat mask = cv::Mat::zeros(120, 160, CV_8U);
  cv::line(mask, {20, 60}, {140, 60}, cv::Scalar(255), 5);
  cv::line(mask, {80, 10}, {80, 110}, cv::Scalar(255), 5);
  const std::vector<PixelStroke> s = strokes_of(mask);
  ASSERT_EQ(s.size(), 2u);
  for (const PixelStroke& stroke : s) {
    const cv::Point2d d = stroke.back() - stroke.front();
    // Each goes straight through the crossing: horizontal or vertical end to end.
    EXPECT_TRUE(std::abs(d.x) < 3 || std::abs(d.y) < 3) << d;
    EXPECT_GT(stroke_length(stroke), 95.0);
  }
}

TEST(StrokesFromGraph, ATeeKeepsItsBarWholeAndItsStemApart) {
  // At a T the bar goes straight on through the junction; the stem turns 90 degrees, more than
  // the 45 allowed, so it is a stroke of its own.
  cv::Mat mask = cv::Mat::zeros(120, 160, CV_8U);
  cv::line(mask, {20, 60}, {140, 60}, cv::Scalar(255), 5);
  cv::line(mask, {80, 60}, {80, 10}, cv::Scalar(255), 5);
  const std::vector<PixelStroke> s = strokes_of(mask);
  ASSERT_EQ(s.size(), 2u);
  const double l0 = stroke_length(s[0]), l1 = stroke_length(s[1]);
  EXPECT_NEAR(std::max(l0, l1), 118.0, 6.0);  // the bar, through the junction
  EXPECT_NEAR(std::min(l0, l1), 48.0, 6.0);   // the stem
}

TEST(SmoothAndSimplify, AStaircaseLineBecomesItsChord) {
  // A one-pixel line at a shallow slope is a staircase; smoothed and simplified it is two
  // points within half a pixel of the true line.
  PixelStroke stair;
  for (int x = 0; x <= 100; ++x) stair.emplace_back(x, std::round(x * 0.3));
  const auto simple = simplify_strokes(smooth_strokes({stair}, 2), 0.5);
  ASSERT_EQ(simple.size(), 1u);
  EXPECT_EQ(simple[0].size(), 2u);
  EXPECT_EQ(simple[0].front(), stair.front());  // open strokes keep their ends
  EXPECT_EQ(simple[0].back(), stair.back());
  // Without smoothing a tight tolerance keeps the steps.
  EXPECT_GT(simplify_strokes({stair}, 0.2)[0].size(), 10u);
}

TEST(SmoothAndSimplify, ClosedStrokesStayClosed) {
  PixelStroke ring;
  for (int i = 0; i < 200; ++i) {
    const double a = 2 * CV_PI * i / 200;
    ring.emplace_back(std::round(50 + 30 * std::cos(a)), std::round(50 + 30 * std::sin(a)));
  }
  ring.push_back(ring.front());
  const auto out = simplify_strokes(smooth_strokes({ring}, 2), 0.3);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].front(), out[0].back());
  EXPECT_GT(out[0].size(), 12u);
  for (const cv::Point2d& p : out[0]) EXPECT_NEAR(cv::norm(p - cv::Point2d(50, 50)), 30.0, 1.0);
}

}  // namespace
}  // namespace testbed::drawing
