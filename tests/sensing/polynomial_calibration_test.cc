#include "sensing/polynomial_calibration.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace testbed::sensing {
namespace {

double cubic(double x) { return 0.8 - 0.015 * x + 2.5e-5 * x * x - 4.0e-9 * x * x * x; }

TEST(PolynomialCalibration, RecoversAKnownCubicExactly) {
  std::vector<double> raw, ref;
  for (int i = 0; i <= 60; ++i) {
    raw.push_back(100.0 + 15.0 * i);  // 100 .. 1000 counts
    ref.push_back(cubic(raw.back()));
  }
  const PolynomialCalibration cal = PolynomialCalibration::fit(raw, ref, 3);
  EXPECT_EQ(cal.degree(), 3);
  const Eigen::VectorXd c = cal.power_coefficients();
  EXPECT_NEAR(c(0), 0.8, 1e-9);
  EXPECT_NEAR(c(1), -0.015, 1e-11);
  EXPECT_NEAR(c(2), 2.5e-5, 1e-14);
  EXPECT_NEAR(c(3), -4.0e-9, 1e-17);
  EXPECT_LT(cal.fit_residual_rms_n(), 1e-12);
  for (double x : {123.0, 555.5, 987.0}) EXPECT_NEAR(cal.evaluate(x), cubic(x), 1e-12);
  std::printf("cubic: c = [%.12g %.12g %.12g %.12g], residual RMS %.3g N\n", c(0), c(1), c(2), c(3),
              cal.fit_residual_rms_n());
}

TEST(PolynomialCalibration, RecoversAKnownCubicFromNoisyReadings) {
  std::mt19937 rng(3u);
  std::normal_distribution<double> noise(0.0, 0.1);  // sqrt of the thesis's 0.01 N^2
  std::vector<double> raw, ref;
  for (int i = 0; i < 2000; ++i) {
    raw.push_back(100.0 + 0.45 * i);
    ref.push_back(cubic(raw.back()) + noise(rng));
  }
  const PolynomialCalibration cal = PolynomialCalibration::fit(raw, ref, 3);
  EXPECT_NEAR(cal.fit_residual_rms_n(), 0.1, 0.01);
  double max_error = 0.0;
  for (double x = 100.0; x <= 1000.0; x += 10.0) {
    max_error = std::max(max_error, std::abs(cal.evaluate(x) - cubic(x)));
  }
  EXPECT_LT(max_error, 0.03);
  std::printf("noisy cubic: residual RMS %.4f N, max curve error %.4f N\n",
              cal.fit_residual_rms_n(), max_error);
}

TEST(PolynomialCalibration, FirstDegreeFitGivesTheArduinoFormula) {
  // Kitchen-scale data: grams g, counts s = 155.7811 + 0.51620 g, newtons = g * 9.81 / 1000.
  std::vector<double> counts, newtons;
  for (double grams = 0.0; grams <= 1000.0; grams += 50.0) {
    counts.push_back(155.7811 + 0.51620 * grams);
    newtons.push_back(grams * 9.81 / 1000.0);
  }
  const PolynomialCalibration cal = PolynomialCalibration::fit(counts, newtons, 1);
  const Eigen::VectorXd c = cal.power_coefficients();
  EXPECT_NEAR(c(1), 9.81 / 1000.0 / 0.51620, 1e-12);
  EXPECT_NEAR(c(0), -155.7811 * 9.81 / 1000.0 / 0.51620, 1e-9);
  EXPECT_NEAR(cal.evaluate(600.0), (600.0 - 155.7811) / 0.51620 / 1000.0 * 9.81, 1e-10);
  EXPECT_NEAR(cal.residual_rms_n(counts, newtons), 0.0, 1e-12);
}

TEST(PolynomialCalibration, FromPowerCoefficientsEvaluates) {
  Eigen::VectorXd c(3);
  c << 1.0, -2.0, 0.5;
  const PolynomialCalibration cal = PolynomialCalibration::from_power_coefficients(c);
  EXPECT_DOUBLE_EQ(cal.evaluate(2.0), 1.0 - 4.0 + 2.0);
  EXPECT_EQ(cal.power_coefficients(), c);
}

TEST(PolynomialCalibration, RejectsBadInput) {
  EXPECT_THROW(PolynomialCalibration::fit({1, 2, 3}, {1, 2}, 1), std::invalid_argument);
  EXPECT_THROW(PolynomialCalibration::fit({1, 2, 3}, {1, 2, 3}, -1), std::invalid_argument);
  EXPECT_THROW(PolynomialCalibration::fit({1, 2}, {1, 2}, 2), std::invalid_argument);
  EXPECT_THROW(PolynomialCalibration::fit({1, 1, 1, 2}, {1, 2, 3, 4}, 2), std::invalid_argument);
  EXPECT_THROW(PolynomialCalibration::fit({1, std::nan(""), 3}, {1, 2, 3}, 1),
               std::invalid_argument);
  // Degree 0 on constant readings is fine: the mean.
  const PolynomialCalibration mean = PolynomialCalibration::fit({4, 4, 4}, {1, 2, 3}, 0);
  EXPECT_NEAR(mean.evaluate(4.0), 2.0, 1e-15);
}

}  // namespace
}  // namespace testbed::sensing
