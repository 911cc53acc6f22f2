// Stage 6: tours over strokes. Checked against brute force on small sets and against the
// greedy baseline on large ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "drawing/stroke_tour.h"

namespace testbed::drawing {
namespace {

std::vector<StrokeEnds> random_strokes(int n, uint32_t seed, double length = 0.005) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 0.1), a(0, 2 * M_PI);
  std::vector<StrokeEnds> e;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d c(u(rng), u(rng));
    const double t = a(rng);
    const Eigen::Vector2d d(std::cos(t) * length, std::sin(t) * length);
    e.push_back({c - d, c + d});
  }
  return e;
}

void expect_permutation(const Tour& t, int n) {
  std::set<int> seen;
  for (const OrientedStroke& s : t) seen.insert(s.stroke);
  EXPECT_EQ(static_cast<int>(t.size()), n);
  EXPECT_EQ(static_cast<int>(seen.size()), n);
}

// The optimum over every order and orientation (n! 2^n tours).
double brute_force(const std::vector<StrokeEnds>& ends, const Eigen::Vector2d& from) {
  std::vector<int> order(ends.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  double best = 1e9;
  do {
    for (unsigned mask = 0; mask < (1u << ends.size()); ++mask) {
      Tour t;
      for (size_t k = 0; k < order.size(); ++k) t.push_back({order[k], ((mask >> k) & 1u) != 0});
      best = std::min(best, pen_up_length(ends, t, from));
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(PenUpLength, SumsTheGapsFromTheStartPoint) {
  const std::vector<StrokeEnds> e = {{{0, 0}, {1, 0}}, {{1, 1}, {3, 1}}};
  EXPECT_DOUBLE_EQ(pen_up_length(e, {{0, false}, {1, false}}, {0, 0}), 1.0);
  // Stroke 1 reversed starts at (3, 1) and ends at (1, 1); stroke 0 reversed starts at (1, 0).
  EXPECT_DOUBLE_EQ(pen_up_length(e, {{1, true}, {0, true}}, {0, 0}), std::hypot(3, 1) + 1.0);
}

TEST(Tours, ImprovedTourIsNeverWorseThanGreedyAndNearTheOptimumOnSmallSets) {
  for (uint32_t seed = 1; seed <= 8; ++seed) {
    const auto ends = random_strokes(6, seed, 0.03);
    const Eigen::Vector2d from(0, 0);
    const Tour greedy = greedy_tour(ends, from);
    Tour tour = greedy;
    const TourImproveStats stats = improve_tour(ends, from, tour, {});
    expect_permutation(tour, 6);
    EXPECT_TRUE(stats.converged);
    const double g = pen_up_length(ends, greedy, from), f = pen_up_length(ends, tour, from);
    const double opt = brute_force(ends, from);
    EXPECT_LE(f, g + 1e-12) << seed;
    EXPECT_GE(f, opt - 1e-12) << seed;
    EXPECT_LE(f, 1.15 * opt) << "seed " << seed << ": greedy " << g << ", optimum " << opt;
  }
}

TEST(Tours, TwoOptAndOrOptBeatGreedyByTenPercentOnManyStrokes) {
  const auto ends = random_strokes(400, 7);
  const Eigen::Vector2d from(-0.1, -0.1);
  const double input = pen_up_length(ends, input_order_tour(400), from);
  const Tour greedy = greedy_tour(ends, from);
  Tour tour = greedy;
  const TourImproveStats stats = improve_tour(ends, from, tour, {});
  expect_permutation(tour, 400);
  EXPECT_TRUE(stats.converged);
  const double g = pen_up_length(ends, greedy, from), f = pen_up_length(ends, tour, from);
  EXPECT_LT(g, input);
  EXPECT_LT(f, 0.9 * g) << "greedy " << g << " final " << f;
  EXPECT_GT(stats.two_opt_moves, 0);
  EXPECT_GT(stats.or_opt_moves, 0);
}

TEST(Tours, AGapCostCanPriceLifts) {
  // Two strokes 1 mm apart end to end and one far away: with a lift cost the tour keeps the
  // free (inked) join; the cost function is what the drawing plan hands in.
  const std::vector<StrokeEnds> e = {
      {{0, 0}, {0.01, 0}}, {{0.011, 0}, {0.02, 0}}, {{0.01, 0.001}, {0.01, 0.05}}};
  const GapCost cost = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double d = (a - b).norm();
    return d + ((std::abs(a.y()) < 1e-12 && std::abs(b.y()) < 1e-12 && d < 0.002) ? 0.0 : 1.0);
  };
  Tour t = greedy_tour(e, {0, 0}, cost);
  improve_tour(e, {0, 0}, t, {}, cost);
  // 0 then 1 (the join), then 2; or 2 first and then 0, 1.
  const auto pos = [&](int s) {
    return std::find_if(t.begin(), t.end(),
                        [&](const OrientedStroke& o) { return o.stroke == s; }) -
           t.begin();
  };
  EXPECT_EQ(std::abs(pos(0) - pos(1)), 1);
}

TEST(Tours, TimeLimitStopsTheSearch) {
  const auto ends = random_strokes(2000, 3);
  Tour tour = greedy_tour(ends, {0, 0});
  TourImproveOptions o;
  o.time_limit_s = 0.0;
  const TourImproveStats stats = improve_tour(ends, {0, 0}, tour, o);
  EXPECT_EQ(stats.passes, 1);
  EXPECT_TRUE(stats.hit_time_limit || stats.converged);
  expect_permutation(tour, 2000);
}

}  // namespace
}  // namespace testbed::drawing
