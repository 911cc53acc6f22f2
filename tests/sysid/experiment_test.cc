#include "sysid/experiment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace testbed::sysid {
namespace {

TEST(RandomStepReference, TogglesBetweenTheTwoLevelsWithHoldsInRange) {
  const RandomStepReferenceConfig config{2.0, 6.0, 5, 50, 7};
  const Eigen::VectorXd r = RandomStepReference(config).generate(20000);
  std::vector<int> holds;
  int run = 1;
  for (Eigen::Index t = 1; t < r.size(); ++t) {
    ASSERT_TRUE(r(t) == 2.0 || r(t) == 6.0);
    if (r(t) == r(t - 1)) {
      ++run;
    } else {
      holds.push_back(run);
      run = 1;
    }
  }
  EXPECT_EQ(r(0), 2.0);
  ASSERT_GT(holds.size(), 500u);
  double mean_hold = 0.0;
  for (int hold : holds) {
    EXPECT_GE(hold, 5);
    EXPECT_LE(hold, 50);
    mean_hold += hold;
  }
  EXPECT_NEAR(mean_hold / static_cast<double>(holds.size()), 27.5, 1.5);
}

TEST(RandomStepReference, IsDeterministicPerSeed) {
  RandomStepReferenceConfig config;
  const Eigen::VectorXd first = RandomStepReference(config).generate(1000);
  EXPECT_EQ(first, RandomStepReference(config).generate(1000));
  config.seed = 2;
  EXPECT_NE(first, RandomStepReference(config).generate(1000));
}

TEST(RandomStepReference, RejectsAnEmptyHoldRange) {
  EXPECT_THROW(RandomStepReference({0.0, 1.0, 10, 5, 1}), std::invalid_argument);
}

TEST(WhiteNoise, HasTheRequestedMomentsAndIsReproducible) {
  const Eigen::VectorXd e = white_noise(100001, 0.3, 9);
  EXPECT_NEAR(e.mean(), 0.0, 0.005);
  EXPECT_NEAR(std::sqrt((e.array() - e.mean()).square().mean()), 0.3, 0.005);
  const double lag1 = e.head(e.size() - 1).dot(e.tail(e.size() - 1)) / e.squaredNorm();
  EXPECT_NEAR(lag1, 0.0, 0.01);
  EXPECT_EQ(e, white_noise(100001, 0.3, 9));
}

TEST(SimulateWithWhiteNoise, ZeroNoiseIsTheDeterministicResponse) {
  Eigen::VectorXd a(2), b(1), c(1);
  a << 1.0, -0.5;
  b << 1.0;
  c << 1.0;
  const PolynomialModel model(a, b, c, 1, 0.02);
  const IoData data = simulate_with_white_noise(model, Eigen::VectorXd::Ones(50), 0.0, 1);
  EXPECT_EQ(data.y(0), 0.0);           // one sample of delay
  EXPECT_NEAR(data.y(49), 2.0, 1e-9);  // static gain B(1)/A(1) = 2
  EXPECT_DOUBLE_EQ(data.sample_time_s, 0.02);
}

}  // namespace
}  // namespace testbed::sysid
