#include "sensing/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace testbed::sensing {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("SensorModelParams: " + message);
}

// A double in (0, 1) with 53 random bits from two 32-bit draws (both ends excluded so the polar
// method never takes log(0)).
double uniform_open(std::mt19937& rng) {
  const std::uint64_t high = rng() >> 5;                                        // 27 bits
  const std::uint64_t low = rng() >> 6;                                         // 26 bits
  return (static_cast<double>((high << 26) | low) + 0.5) / 9007199254740992.0;  // 2^53
}

}  // namespace

double AdcParams::levels() const { return std::ldexp(1.0, bits); }
double AdcParams::step_n() const { return 1.0 / counts_per_newton; }
double AdcParams::range_n() const { return levels() * step_n(); }
double AdcParams::min_force_n() const { return -zero_force_counts / counts_per_newton; }
double AdcParams::max_force_n() const {
  return (levels() - 1.0 - zero_force_counts) / counts_per_newton;
}
AdcParams AdcParams::arduino() {
  AdcParams adc;
  adc.enabled = true;
  return adc;
}

void validate(const SensorModelParams& p) {
  require(std::isfinite(p.update_rate_hz) && p.update_rate_hz > 0.0,
          "update_rate_hz must be finite and > 0, got " + std::to_string(p.update_rate_hz));
  require(std::isfinite(p.sample_rate_hz) && p.sample_rate_hz > 0.0,
          "sample_rate_hz must be finite and > 0, got " + std::to_string(p.sample_rate_hz));
  require(p.sample_rate_hz <= p.update_rate_hz,
          "sample_rate_hz (" + std::to_string(p.sample_rate_hz) +
              ") must not exceed update_rate_hz (" + std::to_string(p.update_rate_hz) + ")");
  require(std::isfinite(p.bias_n), "bias_n must be finite");
  require(std::isfinite(p.gain) && p.gain > 0.0, "gain must be finite and > 0");
  require(std::isfinite(p.noise_variance_n2) && p.noise_variance_n2 >= 0.0,
          "noise_variance_n2 must be finite and >= 0, got " + std::to_string(p.noise_variance_n2));
  require(p.filter_window_samples >= 1,
          "filter_window_samples must be >= 1, got " + std::to_string(p.filter_window_samples));
  require(p.delay_samples >= 0,
          "delay_samples must be >= 0, got " + std::to_string(p.delay_samples));
  if (p.adc.enabled) {
    require(p.adc.bits >= 1 && p.adc.bits <= 30,
            "adc.bits must be in [1, 30], got " + std::to_string(p.adc.bits));
    require(std::isfinite(p.adc.counts_per_newton) && p.adc.counts_per_newton > 0.0,
            "adc.counts_per_newton must be finite and > 0, got " +
                std::to_string(p.adc.counts_per_newton));
    require(std::isfinite(p.adc.zero_force_counts), "adc.zero_force_counts must be finite");
  }
}

SensorModel::SensorModel(const SensorModelParams& params, std::uint32_t seed)
    : params_(params), seed_(seed) {
  validate(params_);
  phase_increment_ = params_.sample_rate_hz / params_.update_rate_hz;
  noise_stddev_n_ = std::sqrt(params_.noise_variance_n2);
  reset();
}

void SensorModel::reset() {
  state_ = State{};
  state_.rng.seed(seed_);
  state_.filter_buffer_n.assign(static_cast<std::size_t>(params_.filter_window_samples), 0.0);
  state_.delay_buffer_n.assign(static_cast<std::size_t>(params_.delay_samples) + 1, 0.0);
}

double SensorModel::standard_normal() {
  if (state_.has_spare_normal) {
    state_.has_spare_normal = false;
    return state_.spare_normal;
  }
  double u = 0.0, v = 0.0, s = 0.0;
  do {
    u = 2.0 * uniform_open(state_.rng) - 1.0;
    v = 2.0 * uniform_open(state_.rng) - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  state_.spare_normal = v * factor;
  state_.has_spare_normal = true;
  return u * factor;
}

double SensorModel::sample(double true_force_n) {
  double x_n = params_.gain * true_force_n + params_.bias_n;
  if (noise_stddev_n_ > 0.0) x_n += noise_stddev_n_ * standard_normal();

  double q_n = x_n;
  if (params_.adc.enabled) {
    const AdcParams& adc = params_.adc;
    const double counts = std::clamp(
        std::round(adc.zero_force_counts + adc.counts_per_newton * x_n), 0.0, adc.levels() - 1.0);
    state_.last_adc_counts = static_cast<int>(counts);
    q_n = (counts - adc.zero_force_counts) / adc.counts_per_newton;
  }

  // Moving average: the sum is recomputed over the window (no running-sum drift).
  std::vector<double>& window = state_.filter_buffer_n;
  window[state_.filter_index] = q_n;
  state_.filter_index = (state_.filter_index + 1) % window.size();
  double sum_n = 0.0;
  for (double value : window) sum_n += value;
  const double averaged_n = sum_n / static_cast<double>(window.size());

  // Delay line of D + 1 cells: write the newest, read the one written D samples ago.
  std::vector<double>& delay = state_.delay_buffer_n;
  delay[state_.delay_index] = averaged_n;
  state_.delay_index = (state_.delay_index + 1) % delay.size();
  ++state_.samples_taken;
  return delay[state_.delay_index];  // oldest cell (the newest when D = 0)
}

double SensorModel::step(double true_force_n) {
  state_.sampled_last_step = false;
  if (samples_on_next_step()) {
    state_.sample_phase -= 1.0;
    state_.output_n = sample(true_force_n);
    state_.sampled_last_step = true;
  }
  state_.sample_phase += phase_increment_;
  return state_.output_n;
}

std::vector<double> SensorModel::apply(const std::vector<double>& true_force_n) {
  std::vector<double> measured_n;
  measured_n.reserve(true_force_n.size());
  for (double f : true_force_n) measured_n.push_back(step(f));
  return measured_n;
}

}  // namespace testbed::sensing
