#include "tasks/force_reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sysid/experiment.h"

namespace testbed::tasks {

ForceReferenceProfile::ForceReferenceProfile(const scenario::ForceReferenceConfig& config,
                                             double rate_hz, double duration_s, std::uint32_t seed)
    : config_(config) {
  if (config.low_N == config.high_N) {
    throw std::invalid_argument("reference.low_N equals reference.high_N: no step to follow");
  }
  if (config.type == "step") {
    steps_.push_back({config.step_time_s, config.low_N, config.high_N});
  } else if (config.type == "square") {
    const double half = config.period_s / 2.0;
    bool high = true;
    for (double t = config.step_time_s; t < duration_s; t += half, high = !high) {
      steps_.push_back(
          {t, high ? config.low_N : config.high_N, high ? config.high_N : config.low_N});
    }
  } else {
    if (config.min_hold_s > config.max_hold_s) {
      throw std::invalid_argument("reference.min_hold_s is above reference.max_hold_s");
    }
    sysid::RandomStepReferenceConfig r;
    r.low_level_n = config.low_N;
    r.high_level_n = config.high_N;
    r.min_hold_samples = std::max(1, static_cast<int>(std::lround(config.min_hold_s * rate_hz)));
    r.max_hold_samples =
        std::max(r.min_hold_samples, static_cast<int>(std::lround(config.max_hold_s * rate_hz)));
    r.seed = seed;
    const int n =
        static_cast<int>(std::ceil(std::max(0.0, duration_s - config.step_time_s) * rate_hz)) + 1;
    const Eigen::VectorXd levels = sysid::RandomStepReference(r).generate(n);
    // The generator starts at the low level: the first step is the first change, like the
    // other profiles (low before step_time_s).
    double previous = config.low_N;
    for (int k = 0; k < n; ++k) {
      if (levels[k] != previous) {
        steps_.push_back({config.step_time_s + k / rate_hz, previous, levels[k]});
        previous = levels[k];
      }
    }
  }
}

double ForceReferenceProfile::at(double t_s) const {
  double value = config_.low_N;
  // A small tolerance so a step at t lands on the control cycle at t despite rounding.
  for (const ForceStep& s : steps_) {
    if (t_s + 1e-9 >= s.t_s) value = s.to_N;
  }
  return value;
}

double ForceReferenceProfile::max_N() const { return std::max(config_.low_N, config_.high_N); }

}  // namespace testbed::tasks
