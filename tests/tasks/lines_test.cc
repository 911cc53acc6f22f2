// Seed 1's geometry: two lines exactly `spacing` apart from any two taught points at least that
// far apart, and the ink measurements that check a drawing of them.
#include <gtest/gtest.h>

#include <random>

#include "tasks/line_metrics.h"
#include "tasks/parallel_lines.h"

namespace testbed::tasks {
namespace {

double distance_between_lines(const ParallelLines& l) {
  // Distance of line 2's points from line 1 (both points: the lines must also be parallel).
  const Eigen::Vector2d n(-l.direction.y(), l.direction.x());
  return (l.p3 - l.p1).dot(n);
}

TEST(ParallelLines, SpacingIsExactWhateverTheDistanceBetweenTheTaughtPoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-0.1, 0.1);
  int cases = 0;
  while (cases < 1000) {
    const Eigen::Vector2d s(coord(rng), coord(rng)), e(coord(rng), coord(rng));
    if ((e - s).norm() < 0.1) continue;
    ++cases;
    const ParallelLines l = parallel_lines(s, e, 0.05, 0.10);
    EXPECT_NEAR(distance_between_lines(l), 0.10, 1e-12);
    const Eigen::Vector2d n(-l.direction.y(), l.direction.x());
    EXPECT_NEAR((l.p4 - l.p1).dot(n), 0.10, 1e-12);  // p4 on line 2 too
    EXPECT_NEAR((l.p2 - l.p1).norm(), 0.05, 1e-12);
    EXPECT_NEAR((l.p4 - l.p3).norm(), 0.05, 1e-12);
    EXPECT_EQ(l.p1, s);  // line 1 starts at the taught start
    EXPECT_EQ(l.p4, e);  // line 2 ends at the taught end
    EXPECT_NEAR(l.direction.norm(), 1.0, 1e-12);
    EXPECT_GE(l.direction.dot(e - s), 0.0);  // drawn towards the end point
  }
}

TEST(ParallelLines, PointsExactlySpacingApartGiveSideBySideLines) {
  const ParallelLines l = parallel_lines({0, 0}, {0.1, 0}, 0.05, 0.10);
  EXPECT_NEAR(l.direction.dot(Eigen::Vector2d(1, 0)), 0.0, 1e-12);  // perpendicular to S->E
  EXPECT_NEAR(distance_between_lines(l), 0.10, 1e-12);
}

TEST(ParallelLines, PointsCloserThanTheSpacingAreAnError) {
  try {
    parallel_lines({0, 0}, {0.06, 0.05}, 0.05, 0.10);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "the taught points are 78.1 mm apart, closer than the line spacing (100.0 mm)");
  }
}

std::vector<Eigen::Vector2d> samples(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int n,
                                     double wiggle) {
  std::vector<Eigen::Vector2d> pts;
  const Eigen::Vector2d dir = (b - a).normalized(), nrm(-dir.y(), dir.x());
  for (int i = 0; i <= n; ++i) {
    const double u = static_cast<double>(i) / n;
    // cos(6 pi u) is even about the middle and has zero mean: it tilts and shifts no fit.
    pts.push_back(a + u * (b - a) + wiggle * std::cos(6.0 * M_PI * u) * nrm);
  }
  return pts;
}

TEST(LineMetrics, MeasuresLengthStraightnessSpacingAndAngle) {
  const ParallelLines l = parallel_lines({-0.06, -0.04}, {0.06, 0.04}, 0.05, 0.10);
  const std::vector<outputs::Stroke> ink = {samples(l.p1, l.p2, 400, 0.0002),
                                            samples(l.p3, l.p4, 400, 0.0)};
  const TwoLinesMetrics m = measure_two_lines(ink, l.p1, l.p4);
  EXPECT_EQ(m.strokes, 2);
  EXPECT_NEAR(m.line1.length_m, 0.05, 2e-6);
  EXPECT_NEAR(m.line2.length_m, 0.05, 1e-12);
  EXPECT_NEAR(m.line1.straightness_m, 0.0002, 2e-5);  // the wiggle's amplitude
  EXPECT_NEAR(m.line2.straightness_m, 0.0, 1e-12);
  EXPECT_NEAR(m.spacing_m, 0.10, 2e-5);
  EXPECT_NEAR(m.angle_deg, 0.0, 0.05);
  EXPECT_NEAR(m.start_error_m, 0.0002, 1e-12);  // the wiggle starts at its crest
  EXPECT_NEAR(m.end_error_m, 0.0, 1e-12);
}

TEST(LineMetrics, AngleBetweenNonParallelLines) {
  const std::vector<outputs::Stroke> ink = {
      samples({0, 0}, {0.05, 0}, 10, 0.0),
      samples({0, 0.1}, {0.05, 0.1 + 0.05 * std::tan(0.01)}, 10, 0.0)};
  const TwoLinesMetrics m = measure_two_lines(ink, {0, 0}, {0.05, 0.1});
  EXPECT_NEAR(m.angle_deg, 0.01 * 180.0 / M_PI, 1e-9);
}

TEST(LineMetrics, NeedsTwoStrokes) {
  EXPECT_THROW(measure_two_lines({samples({0, 0}, {0.05, 0}, 10, 0.0)}, {0, 0}, {0, 0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace testbed::tasks
