// The whole pipeline on the bundled image and on generated ones: the planned strokes lie on the
// image's skeleton, the tour beats greedy, and images with nothing to draw are refused.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include "media_io/image_file.h"

#include "drawing/chamfer.h"
#include "drawing/drawing_plan.h"
#include "drawing/test_drawing.h"

namespace testbed::drawing {
namespace {

const Eigen::Vector2d kA4(0.297, 0.210);

TEST(TestDrawing, TheBundledImageIsTheGeneratedOne) {
  const cv::Mat bundled = media_io::read_image(
      TESTBED_SOURCE_DIR "/scenarios/images/line_drawing.png", media_io::ImageColor::kGrey);
  ASSERT_FALSE(bundled.empty());
  const cv::Mat made = make_test_drawing();
  ASSERT_EQ(bundled.size(), made.size());
  EXPECT_EQ(cv::countNonZero(bundled != made), 0)
      << "regenerate scenarios/images/line_drawing.png from make_test_drawing()";
}

TEST(PlanDrawing, StrokesLieOnTheSkeletonOfTheBundledImage) {
  DrawingOptions o;
  o.width_m = 0.16;
  const DrawingPlan p = plan_drawing(make_test_drawing(), o, kA4, {0, 0});
  EXPECT_GE(p.strokes.size(), 25u);
  EXPECT_LE(p.strokes.size(), 60u);
  // 160 x 112 mm on the paper.
  EXPECT_NEAR(p.placement.height_m(), 0.112, 1e-12);
  // The plan (before any robot) reproduces the skeleton: mean within 0.05 mm, all of it covered.
  const ChamferResult c = chamfer_distance(p.drawn, p.target, 0.05e-3, 0.5e-3);
  EXPECT_LT(c.mean_m, 0.05e-3);
  EXPECT_LT(c.p95_m, 0.15e-3);
  EXPECT_GT(c.target_covered_fraction, 0.999);
  // Every stroke is drawn once, in tour order.
  ASSERT_EQ(p.drawn.size(), p.strokes.size());
  EXPECT_EQ(p.pen_stays_down.size(), p.tour.size());
  // Orders: the final tour beats greedy, which beats the order the strokes were found in.
  EXPECT_LT(p.final_order.pen_up_m, p.greedy.pen_up_m);
  EXPECT_LT(p.greedy.pen_up_m, p.input_order.pen_up_m);
  double down = 0.0;
  for (const PaperStroke& s : p.drawn) {
    for (size_t i = 1; i < s.size(); ++i) down += (s[i] - s[i - 1]).norm();
  }
  EXPECT_NEAR(down, p.pen_down_m, 1e-12);
}

TEST(PlanDrawing, TourIsAtLeastTenPercentShorterThanGreedyOnManyStrokes) {
  DrawingOptions o;
  o.width_m = 0.2;
  const DrawingPlan p = plan_drawing(make_random_drawing(1000, 400, 11), o, kA4, {-0.1, -0.1});
  EXPECT_GE(p.strokes.size(), 380u);
  EXPECT_LT(p.final_order.pen_up_m, 0.9 * p.greedy.pen_up_m)
      << "greedy " << p.greedy.pen_up_m << " final " << p.final_order.pen_up_m;
  EXPECT_TRUE(p.improve.converged);
}

TEST(PlanDrawing, RefusesImagesWithNothingToDraw) {
  DrawingOptions o;
  const auto error_of = [&](const cv::Mat& img) -> std::string {
    try {
      plan_drawing(img, o, kA4, {0, 0});
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_NE(error_of(cv::Mat(100, 100, CV_8U, cv::Scalar(255))).find("all white"),
            std::string::npos);
  EXPECT_NE(error_of(cv::Mat(100, 100, CV_8U, cv::Scalar(0))).find("all black"), std::string::npos);
  // A filled disc thins to a point: no stroke is left.
  cv::Mat dot(100, 100, CV_8U, cv::Scalar(255));
  cv::circle(dot, {50, 50}, 6, cv::Scalar(0), cv::FILLED);
  EXPECT_NE(error_of(dot).find("no strokes"), std::string::npos) << error_of(dot);
  // Too wide for the sheet.
  o.width_m = 0.4;
  EXPECT_NE(error_of(make_test_drawing()).find("leaves the"), std::string::npos);
}

}  // namespace
}  // namespace testbed::drawing
