// Stages 2-3: thinning to one-pixel lines, the skeleton as a graph, and spur pruning that never
// cuts a real line into pieces.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "drawing/skeleton.h"
#include "drawing/skeleton_graph.h"

namespace testbed::drawing {
namespace {

cv::Mat blank(int rows = 120, int cols = 160) { return cv::Mat::zeros(rows, cols, CV_8U); }

int count_nodes_of_degree(const SkeletonGraph& g, int degree) {
  int n = 0;
  for (int i = 0; i < static_cast<int>(g.nodes.size()); ++i) n += g.degree(i) == degree;
  return n;
}

TEST(Skeletonize, ThinsAThickBarToOnePixelOnItsCentreLine) {
  for (const Thinning method : {Thinning::kZhangSuen, Thinning::kGuoHall}) {
    cv::Mat mask = blank();
    cv::rectangle(mask, {20, 56}, {140, 64}, cv::Scalar(255), cv::FILLED);  // 9 px thick, row 60
    const cv::Mat sk = skeletonize(mask, method);
    for (int c = 30; c <= 130; ++c) {
      int on = 0, row = -1;
      for (int r = 0; r < sk.rows; ++r) {
        if (sk.at<unsigned char>(r, c)) ++on, row = r;
      }
      ASSERT_EQ(on, 1) << "column " << c;
      EXPECT_NEAR(row, 60, 1);
    }
    // Every pixel: 1 (end) or 2 (line) neighbours on a bar.
    for (int r = 0; r < sk.rows; ++r) {
      for (int c = 0; c < sk.cols; ++c) {
        if (sk.at<unsigned char>(r, c)) {
          EXPECT_LE(skeleton_neighbours(sk, r, c), 2);
        }
      }
    }
  }
}

TEST(Skeletonize, SlantedAndCurvedLinesHaveNoRedundantCornerPixels) {
  cv::Mat mask = blank();
  cv::line(mask, {10, 10}, {150, 100}, cv::Scalar(255), 5);
  cv::circle(mask, {80, 60}, 40, cv::Scalar(255), 5);
  const cv::Mat sk = skeletonize(mask, Thinning::kZhangSuen);
  const SkeletonGraph g = build_skeleton_graph(sk);
  // A line through a circle: 2 crossings (junctions of degree 4), 2 free ends; branches: the
  // line's 3 pieces and the circle's 2 arcs.
  EXPECT_EQ(count_nodes_of_degree(g, 1), 2);
  EXPECT_EQ(count_nodes_of_degree(g, 4), 2);
  EXPECT_EQ(g.branches.size(), 5u);
}

TEST(SkeletonGraph, CrossHasOneJunctionOfDegreeFour) {
  cv::Mat mask = blank();
  cv::line(mask, {20, 60}, {140, 60}, cv::Scalar(255), 5);
  cv::line(mask, {80, 10}, {80, 110}, cv::Scalar(255), 5);
  const SkeletonGraph g = build_skeleton_graph(skeletonize(mask, Thinning::kZhangSuen));
  EXPECT_EQ(count_nodes_of_degree(g, 4), 1);
  EXPECT_EQ(count_nodes_of_degree(g, 1), 4);
  ASSERT_EQ(g.branches.size(), 4u);
  double total = 0.0;
  for (const SkeletonBranch& b : g.branches) total += b.length_px();
  // The two lines' skeletons: about 120 + 100 px (thinning eats ~2 px at each free end).
  EXPECT_NEAR(total, 220.0, 10.0);
}

TEST(SkeletonGraph, RingIsOneClosedLoop) {
  cv::Mat mask = blank();
  cv::circle(mask, {80, 60}, 40, cv::Scalar(255), 6);
  const SkeletonGraph g = build_skeleton_graph(skeletonize(mask, Thinning::kGuoHall));
  EXPECT_TRUE(g.nodes.empty());
  ASSERT_EQ(g.branches.size(), 1u);
  EXPECT_TRUE(g.branches[0].closed());
  // Pixel steps (1 or sqrt 2) overestimate a curve's length by up to 8 %.
  EXPECT_GT(g.branches[0].length_px(), 2 * CV_PI * 40 * 0.98);
  EXPECT_LT(g.branches[0].length_px(), 2 * CV_PI * 40 * 1.08);
}

TEST(PruneSpurs, RemovesAShortSpurAndRejoinsTheLine) {
  cv::Mat mask = blank();
  cv::line(mask, {20, 60}, {140, 60}, cv::Scalar(255), 5);
  cv::line(mask, {80, 60}, {80, 52}, cv::Scalar(255), 3);  // an 8 px stub off the line
  SkeletonGraph g = build_skeleton_graph(skeletonize(mask, Thinning::kZhangSuen));
  ASSERT_EQ(g.branches.size(), 3u);
  const PruneStats stats = prune_spurs(g, 12.0);
  EXPECT_EQ(stats.spurs_removed, 1);
  EXPECT_EQ(stats.branches_joined, 1);
  // One branch from one end of the line to the other: not cut where the spur was.
  ASSERT_EQ(g.branches.size(), 1u);
  const SkeletonBranch& b = g.branches[0];
  EXPECT_NEAR(std::abs(b.pixels.front().x - b.pixels.back().x), 116, 4);
  for (const cv::Point& p : b.pixels) EXPECT_NEAR(p.y, 60, 1);
}

TEST(PruneSpurs, KeepsBranchesLongerThanTheSpurLength) {
  cv::Mat mask = blank();
  cv::line(mask, {20, 60}, {140, 60}, cv::Scalar(255), 5);
  cv::line(mask, {80, 60}, {80, 20}, cv::Scalar(255), 5);  // a real 40 px line: a T
  SkeletonGraph g = build_skeleton_graph(skeletonize(mask, Thinning::kZhangSuen));
  EXPECT_EQ(prune_spurs(g, 12.0).spurs_removed, 0);
  EXPECT_EQ(g.branches.size(), 3u);
}

TEST(PruneSpurs, KeepsAShortLineThatIsNotASpur) {
  cv::Mat mask = blank();
  cv::line(mask, {70, 60}, {78, 60}, cv::Scalar(255), 3);  // a dash alone: two free ends
  SkeletonGraph g = build_skeleton_graph(skeletonize(mask, Thinning::kZhangSuen));
  prune_spurs(g, 20.0);
  EXPECT_EQ(g.branches.size(), 1u);
}

}  // namespace
}  // namespace testbed::drawing
