// The summary statistics against values worked out by hand.
#include "analysis/statistics.h"

#include <gtest/gtest.h>

#include <vector>

namespace testbed::analysis {
namespace {

TEST(Statistics, MeanOfSamplesAndOfNone) {
  EXPECT_EQ(mean(std::vector<double>{1.0, 2.0, 6.0}), 3.0);
  EXPECT_EQ(mean(std::vector<double>{}), 0.0);
}

TEST(Statistics, PercentileIsTheSampleAtTheRoundedRank) {
  // Sorted: 1 2 3 4 5 6 7 8 9 10 11; rank round(p * 10).
  const std::vector<double> v = {11, 3, 7, 1, 9, 5, 2, 10, 4, 8, 6};
  EXPECT_EQ(percentile(v, 0.0), 1.0);
  EXPECT_EQ(percentile(v, 0.5), 6.0);
  EXPECT_EQ(percentile(v, 0.99), 11.0);  // rank 9.9 -> 10
  EXPECT_EQ(percentile(v, 0.94), 10.0);  // rank 9.4 -> 9
  EXPECT_EQ(percentile({}, 0.5), 0.0);
  EXPECT_EQ(percentile({4.0}, 0.99), 4.0);
}

}  // namespace
}  // namespace testbed::analysis
