#include "sysid/experiment.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace testbed::sysid {
namespace {

// Uniform in the open interval (0, 1) from one 32-bit draw.
double uniform_open(std::mt19937& generator) {
  return (static_cast<double>(generator()) + 0.5) / 4294967296.0;
}

}  // namespace

RandomStepReference::RandomStepReference(RandomStepReferenceConfig config) : config_(config) {
  if (config_.min_hold_samples < 1 || config_.max_hold_samples < config_.min_hold_samples) {
    throw std::invalid_argument("hold range must satisfy 1 <= min <= max");
  }
}

Eigen::VectorXd RandomStepReference::generate(int samples) const {
  std::mt19937 generator(config_.seed);
  const auto hold_range =
      static_cast<std::uint32_t>(config_.max_hold_samples - config_.min_hold_samples + 1);
  Eigen::VectorXd reference(samples);
  bool high = false;
  int t = 0;
  while (t < samples) {
    // Modulo bias is below range / 2^32, far under anything visible in a hold-time histogram.
    const int hold = config_.min_hold_samples + static_cast<int>(generator() % hold_range);
    const double level = high ? config_.high_level_n : config_.low_level_n;
    for (int i = 0; i < hold && t < samples; ++i) reference(t++) = level;
    high = !high;
  }
  return reference;
}

Eigen::VectorXd white_noise(int samples, double noise_std, std::uint32_t seed) {
  std::mt19937 generator(seed);
  Eigen::VectorXd noise(samples);
  for (int t = 0; t < samples; t += 2) {
    const double radius = std::sqrt(-2.0 * std::log(uniform_open(generator)));
    const double angle = 2.0 * std::numbers::pi * uniform_open(generator);
    noise(t) = noise_std * radius * std::cos(angle);
    if (t + 1 < samples) noise(t + 1) = noise_std * radius * std::sin(angle);
  }
  return noise;
}

IoData simulate_with_white_noise(const PolynomialModel& model, const Eigen::VectorXd& u,
                                 double noise_std, std::uint32_t seed) {
  IoData data;
  data.u = u;
  data.sample_time_s = model.sample_time_s();
  const Eigen::VectorXd e = white_noise(static_cast<int>(u.size()), noise_std, seed);
  data.y = model.simulate(u, e);
  return data;
}

}  // namespace testbed::sysid
