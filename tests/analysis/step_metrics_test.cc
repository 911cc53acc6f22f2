#include "analysis/step_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace testbed::analysis {
namespace {

struct Series {
  std::vector<double> t, y;
};

Series first_order(double tau, double dt, double duration, double y0, double y1) {
  Series s;
  for (double t = 0.0; t <= duration + 1e-12; t += dt) {
    s.t.push_back(t);
    s.y.push_back(y0 + (y1 - y0) * (1.0 - std::exp(-t / tau)));
  }
  return s;
}

// Unit-gain underdamped second order, wn, zeta < 1.
Series second_order(double wn, double zeta, double dt, double duration) {
  Series s;
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double phi = std::acos(zeta);
  for (double t = 0.0; t <= duration + 1e-12; t += dt) {
    s.t.push_back(t);
    s.y.push_back(1.0 -
                  std::exp(-zeta * wn * t) * std::sin(wd * t + phi) / std::sqrt(1.0 - zeta * zeta));
  }
  return s;
}

TEST(StepMetrics, FirstOrderRiseTimesAreTauLn9AndTauLn19) {
  const double tau = 0.05;
  const Series s = first_order(tau, 1e-5, 1.0, 0.0, 5.0);
  const StepMetrics m = compute_step_metrics(s.t, s.y, 0.0, 5.0);
  EXPECT_NEAR(m.rise_time_10_90_s, tau * std::log(9.0), 1e-9);
  EXPECT_NEAR(m.rise_time_5_95_s, tau * std::log(19.0), 1e-9);
  // Settling: |e| <= tol S first holds for good at t = tau ln(1/tol).
  EXPECT_NEAR(m.settling_time_5_s, tau * std::log(20.0), 2e-5);
  EXPECT_NEAR(m.settling_time_2_s, tau * std::log(50.0), 2e-5);
  EXPECT_DOUBLE_EQ(m.overshoot_percent, 0.0);
  EXPECT_NEAR(m.steady_state_error, 0.0, 1e-6);
}

TEST(StepMetrics, NegativeStepFromOffset) {
  const double tau = 0.2;
  const Series s = first_order(tau, 1e-4, 3.0, 8.0, 2.0);
  const StepMetrics m = compute_step_metrics(s.t, s.y, 8.0, 2.0);
  EXPECT_NEAR(m.rise_time_10_90_s, tau * std::log(9.0), 1e-7);
  EXPECT_DOUBLE_EQ(m.overshoot_percent, 0.0);
}

TEST(StepMetrics, SecondOrderOvershootMatchesClosedForm) {
  for (double zeta : {0.2, 0.5, 0.7}) {
    const double wn = 20.0;
    const Series s = second_order(wn, zeta, 1e-5, 3.0);
    const StepMetrics m = compute_step_metrics(s.t, s.y, 0.0, 1.0);
    const double expected = 100.0 * std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta));
    EXPECT_NEAR(m.overshoot_percent, expected, 0.1) << "zeta " << zeta;  // within 0.1 % points
    EXPECT_NEAR(m.peak_time_s, std::numbers::pi / (wn * std::sqrt(1 - zeta * zeta)), 1e-4);
  }
}

TEST(StepMetrics, UnreachedMetricsAreNaN) {
  const Series s = first_order(1.0, 0.01, 0.5, 0.0, 1.0);  // stops at 39 %
  const StepMetrics m = compute_step_metrics(s.t, s.y, 0.0, 1.0);
  EXPECT_TRUE(std::isnan(m.rise_time_10_90_s));
  EXPECT_TRUE(std::isnan(m.settling_time_2_s));
  EXPECT_NEAR(m.steady_state_error, 1.0 - 0.38, 0.05);
}

TEST(StepMetrics, RobustToNoiseWithSmoothingAndBand) {
  const double tau = 0.1, dt = 0.004;
  Series s = first_order(tau, dt, 2.0, 0.0, 5.0);
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 0.1);  // variance 0.01 N^2
  for (double& y : s.y) y += noise(rng);
  StepMetricsOptions o;
  o.smoothing_window = 5;
  o.noise_band = 0.1;
  const StepMetrics m = compute_step_metrics(s.t, s.y, 0.0, 5.0, o);
  EXPECT_NEAR(m.rise_time_10_90_s, tau * std::log(9.0), 0.02);
  EXPECT_LT(m.overshoot_percent, 3.0);
  EXPECT_FALSE(std::isnan(m.settling_time_2_s));
  EXPECT_NEAR(m.settling_time_5_s, tau * std::log(20.0), 0.1);
  EXPECT_NEAR(m.steady_state_error, 0.0, 0.05);
}

TEST(StepMetrics, SamplesBeforeTheStepAreIgnored) {
  Series s = first_order(0.1, 0.001, 2.0, 0.0, 1.0);
  for (double& t : s.t) t += 1.0;
  s.t.insert(s.t.begin(), 0.5);
  s.y.insert(s.y.begin(), 7.0);  // junk before the step
  StepMetricsOptions o;
  o.t_step_s = 1.0;
  const StepMetrics m = compute_step_metrics(s.t, s.y, 0.0, 1.0, o);
  EXPECT_NEAR(m.rise_time_10_90_s, 0.1 * std::log(9.0), 1e-6);
  EXPECT_NEAR(m.settling_time_2_s, 0.1 * std::log(50.0), 2e-3);
}

TEST(StepMetrics, RejectsBadInput) {
  EXPECT_THROW(compute_step_metrics({0.0, 1.0}, {0.0}, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(compute_step_metrics({0.0, 1.0}, {0.0, 1.0}, 1.0, 1.0), std::invalid_argument);
  StepMetricsOptions o;
  o.smoothing_window = 4;
  EXPECT_THROW(compute_step_metrics({0.0, 1.0}, {0.0, 1.0}, 0.0, 1.0, o), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::analysis
