// Ink: strokes start when the pen presses, the paper frame is the sheet's, and the measured
// square comes out of the ink alone.
#include <gtest/gtest.h>

#include "tasks/ink_metrics.h"
#include "tasks/ink_recorder.h"

namespace testbed::tasks {
namespace {

scenario::PaperConfig paper() {
  scenario::PaperConfig p;
  p.center_m = {0.45, 0.0, 0.002};
  p.yaw_rad = M_PI / 2;  // paper x along base y
  return p;
}

TEST(InkRecorder, StrokesStartAndEndWithContact) {
  InkRecorder ink(paper(), {});
  const Eigen::Vector3d p(0.45, 0.0, 0.002);
  ink.add(0.0, p, 0.0);
  ink.add(0.1, p, 2.0);
  ink.add(0.2, p, 2.0);
  ink.add(0.3, p, 0.01);  // under the threshold for two samples: pen up
  ink.add(0.35, p, 0.0);
  ink.add(0.4, p, 1.5);
  EXPECT_EQ(ink.samples().size(), 3u);
  EXPECT_EQ(ink.stroke_count(), 2);
  EXPECT_EQ(ink.samples()[2].stroke, 1);
  EXPECT_EQ(ink.single_sample_dropouts(), 0);
}

TEST(InkRecorder, ASingleSampleOffThePaperIsAHopNotALift) {
  InkRecorder ink(paper(), {});
  const Eigen::Vector3d p(0.45, 0.0, 0.002);
  ink.add(0.0, p, 2.0);
  ink.add(0.1, p, 0.0);  // one sample: the line goes on, the sample is left out and counted
  ink.add(0.2, p, 2.0);
  ink.add(0.3, p, 0.0);
  ink.add(0.4, p, 0.0);  // two: a lift
  ink.add(0.5, p, 2.0);
  EXPECT_EQ(ink.samples().size(), 3u);
  EXPECT_EQ(ink.stroke_count(), 2);
  EXPECT_EQ(ink.samples()[1].stroke, 0);
  EXPECT_EQ(ink.samples()[2].stroke, 1);
  EXPECT_EQ(ink.single_sample_dropouts(), 1);
}

TEST(InkRecorder, PaperFrameFollowsTheSheetsYaw) {
  InkRecorder ink(paper(), {});
  // 10 mm along base +y is 10 mm along paper +x; 10 mm along base +x is paper -y.
  EXPECT_LT((ink.to_paper({0.45, 0.01, 0.002}) - Eigen::Vector2d(0.01, 0.0)).norm(), 1e-15);
  EXPECT_LT((ink.to_paper({0.46, 0.0, 0.002}) - Eigen::Vector2d(0.0, -0.01)).norm(), 1e-15);
}

TEST(InkMetrics, MeasuresASquareFromItsInk) {
  InkRecorder ink(paper(), {});
  const double s = 0.05;
  const std::vector<Eigen::Vector2d> corners = {
      {-s / 2, -s / 2}, {s / 2, -s / 2}, {s / 2, s / 2}, {-s / 2, s / 2}, {-s / 2, -s / 2}};
  double t = 0.0;
  for (size_t c = 0; c + 1 < corners.size(); ++c) {
    for (int i = 0; i < 100; ++i) {
      const Eigen::Vector2d q = corners[c] + (corners[c + 1] - corners[c]) * (i / 100.0);
      // Paper (x, y) -> base (0.45 - y, x).
      ink.add(t += 0.01, {0.45 - q.y(), q.x(), 0.002}, 2.0);
    }
  }
  ink.add(t += 0.01, {0.45 + s / 2, -s / 2, 0.002}, 2.0);
  const InkMetrics m = measure_ink(ink);
  EXPECT_EQ(m.strokes, 1);
  EXPECT_NEAR(m.extent_x_m, 0.05, 1e-12);
  EXPECT_NEAR(m.extent_y_m, 0.05, 1e-12);
  EXPECT_NEAR(m.length_m, 0.2, 1e-12);
  EXPECT_NEAR(m.center_x_m, 0.0, 1e-12);
  EXPECT_NEAR(m.z_mean_base_m, 0.002, 1e-15);
  EXPECT_DOUBLE_EQ(m.force_mean_N, 2.0);
}

}  // namespace
}  // namespace testbed::tasks
