#include "sensing/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace testbed::sensing {
namespace {

std::vector<double> step_series(std::size_t length, std::size_t step_index, double value_n) {
  std::vector<double> f(length, 0.0);
  for (std::size_t i = step_index; i < length; ++i) f[i] = value_n;
  return f;
}

void expect_invalid(const SensorModelParams& params, const std::string& name) {
  try {
    SensorModel model(params);
    FAIL() << "expected std::invalid_argument naming " << name;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(SensorModel, GainAndBiasMakeAnAffineMiscalibration) {
  SensorModelParams p;
  p.gain = 1.08;
  p.bias_n = 0.3;
  SensorModel model(p);
  for (double f : {0.0, 2.0, 5.5, -1.0}) EXPECT_DOUBLE_EQ(model.step(f), 1.08 * f + 0.3);
  p.gain = 0.0;
  expect_invalid(p, "gain");
}

TEST(SensorModel, NoiseVarianceMatchesTheSettingOver20000Samples) {
  SensorModelParams params;
  params.noise_variance_n2 = kThesisNoiseVarianceN2;
  params.bias_n = 0.3;
  SensorModel model(params, 42u);
  const std::vector<double> y = model.apply(std::vector<double>(20000, 1.0));
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double variance = 0.0;
  for (double v : y) variance += (v - mean) * (v - mean);
  variance /= static_cast<double>(y.size() - 1);
  RecordProperty("measured_noise_variance_n2", std::to_string(variance));
  RecordProperty("measured_mean_n", std::to_string(mean));
  EXPECT_NEAR(variance, 0.01, 0.001);  // within 10 %
  EXPECT_NEAR(mean, 1.3, 4.0 * 0.1 / std::sqrt(20000.0));
  std::printf("noise: variance %.6f N^2 (set 0.01), mean %.5f N (expected 1.3)\n", variance, mean);
}

TEST(SensorModel, ArduinoDefaultsMatchTheListing) {
  const AdcParams adc = AdcParams::arduino();
  EXPECT_TRUE(adc.enabled);
  EXPECT_EQ(adc.bits, 10);
  EXPECT_DOUBLE_EQ(adc.levels(), 1024.0);
  EXPECT_NEAR(adc.counts_per_newton, 52.6198, 1e-4);
  EXPECT_NEAR(adc.step_n(), 0.0190042, 1e-7);
  EXPECT_DOUBLE_EQ(adc.step_n(), adc.range_n() / 1024.0);
  // The listing: grams = (s - 155.7811) / 0.51620, newtons = grams / 1000 * 9.81.
  SensorModelParams params;
  params.adc = adc;
  SensorModel model(params);
  const double measured = model.step(5.0);
  const int counts = model.state().last_adc_counts;
  EXPECT_EQ(counts, static_cast<int>(std::round(155.7811 + 5.0 * adc.counts_per_newton)));
  EXPECT_NEAR(measured, (counts - 155.7811) / 0.51620 / 1000.0 * 9.81, 1e-12);
  EXPECT_NEAR(adc.min_force_n(), -2.9605, 1e-3);
  EXPECT_NEAR(adc.max_force_n(), 16.4806, 1e-3);
}

TEST(SensorModel, QuantisationStepIsRangeOverTwoToTheBits) {
  for (int bits : {6, 8, 10}) {
    SensorModelParams params;
    params.adc.enabled = true;
    params.adc.bits = bits;
    const double range_n = 20.0;
    params.adc.counts_per_newton = std::ldexp(1.0, bits) / range_n;
    params.adc.zero_force_counts = std::ldexp(1.0, bits - 1);  // -10 N .. +10 N
    SensorModel model(params);
    std::set<double> levels;
    const int n = 20000;
    for (int i = 0; i < n; ++i) levels.insert(model.step(-9.0 + 18.0 * i / (n - 1)));
    const double expected_step_n = range_n / std::ldexp(1.0, bits);
    double min_gap = 1e9, max_gap = 0.0;
    for (auto it = std::next(levels.begin()); it != levels.end(); ++it) {
      const double gap = *it - *std::prev(it);
      min_gap = std::min(min_gap, gap);
      max_gap = std::max(max_gap, gap);
    }
    EXPECT_NEAR(min_gap, expected_step_n, 1e-12) << bits << " bits";
    EXPECT_NEAR(max_gap, expected_step_n, 1e-12) << bits << " bits";
    EXPECT_DOUBLE_EQ(params.adc.step_n(), expected_step_n);
    // Saturation at the ends of the range.
    EXPECT_NEAR(model.step(1e3), params.adc.max_force_n(), 1e-12);
    EXPECT_NEAR(model.step(-1e3), -10.0, 1e-12);
  }
}

TEST(SensorModel, MovingAverageOfAStepReachesTheFinalValueAfterExactlyWindowSamples) {
  for (int window : {1, 2, 7, 50, 150}) {
    SensorModelParams params;
    params.filter_window_samples = window;
    SensorModel model(params);
    const std::size_t step_at = 20;
    const std::vector<double> y = model.apply(step_series(step_at + 400, step_at, 5.0));
    const std::size_t reached = step_at + static_cast<std::size_t>(window) - 1;  // W-th new sample
    EXPECT_EQ(y[reached], 5.0) << "window " << window;
    if (window > 1) {
      EXPECT_LT(y[reached - 1], 5.0) << "window " << window;
    }
    EXPECT_EQ(y[step_at - 1], 0.0);
    // Linear ramp in between: after j new samples the average is 5 j / W.
    for (int j = 1; j <= window; ++j) {
      EXPECT_NEAR(y[step_at + j - 1], 5.0 * j / window, 1e-12);
    }
  }
}

TEST(SensorModel, DelayShiftsAStepByExactlyTheDelay) {
  for (int delay : {0, 1, 5, 33}) {
    SensorModelParams params;
    params.delay_samples = delay;
    SensorModel model(params);
    const std::size_t step_at = 10;
    const std::vector<double> f = step_series(200, step_at, 2.5);
    const std::vector<double> y = model.apply(f);
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double expected = i >= static_cast<std::size_t>(delay) ? f[i - delay] : 0.0;
      ASSERT_EQ(y[i], expected) << "delay " << delay << " at " << i;
    }
  }
}

TEST(SensorModel, DelayAndFilterCompose) {
  SensorModelParams params;
  params.filter_window_samples = 4;
  params.delay_samples = 3;
  SensorModel model(params);
  const std::vector<double> y = model.apply(step_series(40, 10, 1.0));
  EXPECT_EQ(y[10 + 3 - 1], 0.0);
  EXPECT_EQ(y[10 + 3], 0.25);
  EXPECT_EQ(y[10 + 3 + 3], 1.0);
}

TEST(SensorModel, SampleRateHoldsTheLastSample) {
  SensorModelParams params;
  params.update_rate_hz = 1000.0;
  params.sample_rate_hz = 250.0;
  SensorModel model(params);
  std::vector<double> f(100);
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = static_cast<double>(i);
  const std::vector<double> y = model.apply(f);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const std::size_t held_index = i - i % 4;  // the last sample, taken every 4th update
    EXPECT_EQ(y[i], f[held_index]);
  }
  EXPECT_EQ(model.state().samples_taken, 25);

  params.sample_rate_hz = 300.0;  // non-integer ratio: 300 samples per 1000 updates
  SensorModel odd(params);
  odd.apply(std::vector<double>(1000, 0.0));
  EXPECT_EQ(odd.state().samples_taken, 300);
}

TEST(SensorModel, SameSeedGivesTheSameSeriesBitForBit) {
  SensorModelParams params;
  params.noise_variance_n2 = 0.01;
  params.bias_n = 0.1;
  params.adc = AdcParams::arduino();
  params.filter_window_samples = 50;
  params.delay_samples = 3;
  params.update_rate_hz = 1000.0;
  params.sample_rate_hz = 500.0;
  std::vector<double> f(5000);
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = 5.0 * std::sin(0.01 * static_cast<double>(i));
  SensorModel a(params, 7u), b(params, 7u), c(params, 8u);
  const std::vector<double> ya = a.apply(f), yb = b.apply(f), yc = c.apply(f);
  ASSERT_EQ(ya.size(), yb.size());
  EXPECT_EQ(0, std::memcmp(ya.data(), yb.data(), ya.size() * sizeof(double)));
  EXPECT_NE(ya, yc);
  a.reset();
  const std::vector<double> again = a.apply(f);
  EXPECT_EQ(0, std::memcmp(ya.data(), again.data(), ya.size() * sizeof(double)));
}

TEST(SensorModel, InvalidParametersAreNamed) {
  SensorModelParams p;
  p.filter_window_samples = -3;
  expect_invalid(p, "filter_window_samples");
  p = {};
  p.filter_window_samples = 0;
  expect_invalid(p, "filter_window_samples");
  p = {};
  p.sample_rate_hz = 2000.0;
  p.update_rate_hz = 1000.0;
  expect_invalid(p, "sample_rate_hz");
  p = {};
  p.sample_rate_hz = 0.0;
  expect_invalid(p, "sample_rate_hz");
  p = {};
  p.update_rate_hz = -1.0;
  expect_invalid(p, "update_rate_hz");
  p = {};
  p.delay_samples = -1;
  expect_invalid(p, "delay_samples");
  p = {};
  p.noise_variance_n2 = -0.01;
  expect_invalid(p, "noise_variance_n2");
  p = {};
  p.bias_n = std::nan("");
  expect_invalid(p, "bias_n");
  p = {};
  p.adc.enabled = true;
  p.adc.bits = 0;
  expect_invalid(p, "adc.bits");
  p = {};
  p.adc.enabled = true;
  p.adc.counts_per_newton = 0.0;
  expect_invalid(p, "adc.counts_per_newton");
}

}  // namespace
}  // namespace testbed::sensing
