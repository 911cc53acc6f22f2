// Ink: strokes start when the pen presses, a one-sample hop is not a lift, and the paper frame
// is the sheet's.
#include <gtest/gtest.h>

#include "tool/ink_recorder.h"

namespace testbed::tool {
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

}  // namespace
}  // namespace testbed::tool
