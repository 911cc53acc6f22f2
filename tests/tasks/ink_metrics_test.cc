// The ink metrics: a square drawn by the pen comes out of the ink alone.
#include <gtest/gtest.h>

#include "tasks/ink_metrics.h"
#include "tool/ink_recorder.h"

namespace testbed::tasks {
namespace {

scenario::PaperConfig paper() {
  scenario::PaperConfig p;
  p.center_m = {0.45, 0.0, 0.002};
  p.yaw_rad = M_PI / 2;  // paper x along base y
  return p;
}

TEST(InkMetrics, MeasuresASquareFromItsInk) {
  tool::InkRecorder ink(paper(), {});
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
