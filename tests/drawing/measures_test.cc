// Placement on the paper, pen joins, the SVG export and the chamfer fidelity measure, each
// against numbers worked out by hand.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <regex>

#include "drawing/chamfer.h"
#include "drawing/pen_joins.h"
#include "drawing/placement.h"
#include "drawing/stroke_svg.h"

namespace testbed::drawing {
namespace {

TEST(ImagePlacement, KeepsTheAspectAndPutsTheCentreWhereAsked) {
  const ImagePlacement p{{201, 101}, 0.1, {0.02, -0.01}};
  EXPECT_DOUBLE_EQ(p.metres_per_px(), 0.1 / 201);
  EXPECT_NEAR(p.height_m(), 0.1 * 101 / 201, 1e-15);
  // The centre pixel lands on the centre; image x is paper x, image rows run down paper y.
  EXPECT_LT((p.to_paper({100, 50}) - Eigen::Vector2d(0.02, -0.01)).norm(), 1e-15);
  const Eigen::Vector2d right_top = p.to_paper({200, 0});
  EXPECT_NEAR(right_top.x(), 0.02 + 100 * 0.1 / 201, 1e-15);
  EXPECT_NEAR(right_top.y(), -0.01 + 50 * 0.1 / 201, 1e-15);
  const cv::Point2d back = p.to_pixel(right_top);
  EXPECT_NEAR(back.x, 200, 1e-9);
  EXPECT_NEAR(back.y, 0, 1e-9);
}

TEST(ImagePlacement, RefusesADrawingThatLeavesTheSheet) {
  const Eigen::Vector2d a4(0.297, 0.210);
  EXPECT_NO_THROW(check_on_sheet({{300, 200}, 0.29, {0, 0}}, a4));
  try {
    check_on_sheet({{300, 200}, 0.15, {0.1, 0}}, a4);  // right edge at 0.175 > 0.1485
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("leaves the 297 x 210 mm sheet by 26.5 mm"),
              std::string::npos)
        << e.what();
  }
}

TEST(PenJoins, StayDownOnlyOverShortInkedGaps) {
  // A 1 px-per-mm image: a horizontal ink bar along row 50; strokes on it with a 1 mm gap,
  // and a pair with a 1 mm gap over white.
  cv::Mat mask = cv::Mat::zeros(101, 101, CV_8U);
  cv::line(mask, {10, 50}, {90, 50}, cv::Scalar(255), 3);
  const ImagePlacement p{{101, 101}, 0.101, {0, 0}};
  const auto on_row = [&](double c0, double c1, double r) {
    return PaperStroke{p.to_paper({c0, r}), p.to_paper({c1, r})};
  };
  const std::vector<PaperStroke> strokes = {on_row(10, 40, 50), on_row(41, 90, 50),
                                            on_row(10, 40, 20), on_row(41, 90, 20)};
  const Tour tour = {{0, false}, {1, false}, {2, false}, {3, false}};
  const std::vector<bool> down = pen_stays_down(strokes, tour, mask, p, 1.5e-3);
  EXPECT_FALSE(down[0]);
  EXPECT_TRUE(down[1]);   // 1 mm over ink
  EXPECT_FALSE(down[2]);  // far
  EXPECT_FALSE(down[3]);  // 1 mm, but over white paper
  // Over ink but longer than the cutoff: lifts.
  EXPECT_FALSE(pen_stays_down(strokes, tour, mask, p, 0.5e-3)[1]);
}

TEST(StrokesSvg, OnePathPerStrokeInMillimetresFromTheTopLeftCorner) {
  const std::vector<PaperStroke> s = {{{0, 0}, {0.01, 0.02}}, {{-0.1485, 0.105}, {0, -0.105}}};
  const std::string svg = strokes_svg(s, {0.297, 0.210}, 0.5e-3);
  EXPECT_NE(svg.find("width=\"297.000mm\" height=\"210.000mm\""), std::string::npos);
  EXPECT_NE(svg.find("d=\"M148.500 105.000 L158.500 85.000\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("d=\"M0.000 0.000 L148.500 210.000\""), std::string::npos) << svg;
  const std::regex path("<path ");
  EXPECT_EQ(
      std::distance(std::sregex_iterator(svg.begin(), svg.end(), path), std::sregex_iterator()), 2);
}

TEST(Chamfer, ParallelLinesAreTheirOffsetApart) {
  const std::vector<PaperStroke> target = {{{0, 0}, {0.1, 0}}};
  const std::vector<PaperStroke> ink = {{{0, 0.0002}, {0.1, 0.0002}}};
  const ChamferResult r = chamfer_distance(ink, target, 0.05e-3, 0.5e-3);
  EXPECT_NEAR(r.mean_m, 0.0002, 1e-9);
  EXPECT_NEAR(r.p95_m, 0.0002, 1e-9);
  EXPECT_DOUBLE_EQ(r.target_covered_fraction, 1.0);
  EXPECT_EQ(r.target_samples, 2001u);
}

TEST(Chamfer, AnUndrawnBranchShowsInCoverageAndTheTargetSide) {
  // The target has a second 50 mm line 20 mm away that was never drawn.
  const std::vector<PaperStroke> target = {{{0, 0}, {0.1, 0}}, {{0, 0.02}, {0.05, 0.02}}};
  const std::vector<PaperStroke> ink = {{{0, 0}, {0.1, 0}}};
  const ChamferResult r = chamfer_distance(ink, target, 0.05e-3, 0.5e-3);
  EXPECT_NEAR(r.ink_to_target_mean_m, 0.0, 1e-12);
  EXPECT_NEAR(r.target_covered_fraction, 2001.0 / 3002.0, 1e-12);
  // The second line lies right above the first, so each of its samples is 20 mm from the ink.
  EXPECT_NEAR(r.target_to_ink_mean_m, 0.02 * 1001.0 / 3002.0, 1e-9);
  EXPECT_NEAR(r.max_m, 0.02, 1e-12);
  EXPECT_THROW(chamfer_distance({}, target, 1e-4, 1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::drawing
