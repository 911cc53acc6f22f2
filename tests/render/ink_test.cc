#include "render/ink.h"

#include <gtest/gtest.h>

#include <vector>

namespace testbed::render {
namespace {

std::vector<InkSegment> straight_line(int n, double width) {
  std::vector<InkSegment> ink;
  for (int i = 0; i < n; ++i) {
    ink.push_back(
        {Eigen::Vector3d(0.001 * i, 0, 0), Eigen::Vector3d(0.001 * (i + 1), 0, 0), width});
  }
  return ink;
}

TEST(FitInkToBudget, KeepsVisibleShapeOfInkThatFits) {
  // A zigzag with 1 cm teeth: no two consecutive segments are collinear.
  std::vector<InkSegment> ink;
  for (int i = 0; i < 10; ++i) {
    ink.push_back({Eigen::Vector3d(0.01 * i, 0.01 * (i % 2), 0),
                   Eigen::Vector3d(0.01 * (i + 1), 0.01 * ((i + 1) % 2), 0), 0.002});
  }
  InkStats stats;
  const auto out = fit_ink_to_budget(ink, 10, &stats);
  EXPECT_EQ(out.size(), 10u);
  EXPECT_EQ(stats.drawn, 10u);
  EXPECT_EQ(stats.merged, 0u);
  EXPECT_EQ(stats.dropped, 0u);
}

TEST(FitInkToBudget, MergesInvisiblyEvenWhenInkFits) {
  // Every geom is a draw call, so exact continuations are merged even within budget.
  const auto ink = straight_line(10, 0.002);
  const auto out = fit_ink_to_budget(ink, 100, nullptr);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].to_W.isApprox(ink.back().to_W));
}

TEST(FitInkToBudget, MergesCollinearRunIntoOneSegment) {
  const auto ink = straight_line(1000, 0.002);
  InkStats stats;
  const auto out = fit_ink_to_budget(ink, 5, &stats);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].from_W.isApprox(ink.front().from_W));
  EXPECT_TRUE(out[0].to_W.isApprox(ink.back().to_W));
  EXPECT_EQ(stats.merged, 999u);
  EXPECT_EQ(stats.dropped, 0u);
}

TEST(FitInkToBudget, KeepsCornersAndReversals) {
  // An L and a stroke that doubles back: merging must not cut corners or lose the return leg.
  std::vector<InkSegment> ink;
  for (int i = 0; i < 50; ++i) {
    ink.push_back(
        {Eigen::Vector3d(0.001 * i, 0, 0), Eigen::Vector3d(0.001 * (i + 1), 0, 0), 0.002});
  }
  for (int i = 0; i < 50; ++i) {
    ink.push_back(
        {Eigen::Vector3d(0.05, 0.001 * i, 0), Eigen::Vector3d(0.05, 0.001 * (i + 1), 0), 0.002});
  }
  for (int i = 0; i < 50; ++i) {
    ink.push_back({Eigen::Vector3d(0.05, 0.05 - 0.001 * i, 0),
                   Eigen::Vector3d(0.05, 0.05 - 0.001 * (i + 1), 0), 0.002});
  }
  const auto out = fit_ink_to_budget(ink, 3, nullptr);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(out[0].to_W.isApprox(Eigen::Vector3d(0.05, 0, 0)));
  EXPECT_TRUE(out[1].to_W.isApprox(Eigen::Vector3d(0.05, 0.05, 0)));
  EXPECT_TRUE(out[2].to_W.isApprox(Eigen::Vector3d(0.05, 0.0, 0)));
}

TEST(FitInkToBudget, DropsOldestDisconnectedDotsNotNewest) {
  std::vector<InkSegment> ink;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d p(0.01 * i, 0, 0);  // 1 cm apart: pen lifts between 2 mm dots
    ink.push_back({p, p, 0.002});
  }
  InkStats stats;
  const auto out = fit_ink_to_budget(ink, 10, &stats);
  ASSERT_EQ(out.size(), 10u);
  EXPECT_EQ(stats.dropped, 90u);
  EXPECT_TRUE(out.back().to_W.isApprox(ink.back().to_W));
  EXPECT_TRUE(out.front().from_W.isApprox(ink[90].from_W));
}

TEST(FitInkToBudget, ZeroBudgetDrawsNothingWithoutCrashing) {
  const auto ink = straight_line(3, 0.002);
  InkStats stats;
  EXPECT_TRUE(fit_ink_to_budget(ink, 0, &stats).empty());
  EXPECT_EQ(stats.drawn, 0u);
}

}  // namespace
}  // namespace testbed::render
