#pragma once
// The closed-loop identification experiment of the thesis (sensor programs 2.1/3.1, section
// 4.3.2, Figure 4.4): the force reference jumps between two preset levels and holds each for a
// random number of samples. Plus a simulator of known polynomial models with white noise, so the
// estimators can be checked against a known truth.
//
// Randomness is a seeded std::mt19937 mapped to uniform/normal variates by this file rather than
// by <random>'s distributions, whose algorithms are implementation-defined: the same seed gives
// the same signal with every standard library.
#include <cstdint>

#include <Eigen/Core>

#include "sysid/io_data.h"
#include "sysid/polynomial_model.h"

namespace testbed::sysid {

// The thesis text names the structure (two preset levels, random step lengths, one sample =
// 0.02 s) but gives no numbers: the levels and hold range of Figure 4.4 are only in the figure.
// The defaults below are placeholders chosen for excitation, not values read from the thesis.
struct RandomStepReferenceConfig {
  double low_level_n = 2.0;
  double high_level_n = 6.0;
  int min_hold_samples = 5;   // 0.1 s at Ts = 0.02 s
  int max_hold_samples = 50;  // 1 s
  std::uint32_t seed = 1;
};

class RandomStepReference {
 public:
  explicit RandomStepReference(RandomStepReferenceConfig config);

  // The first `samples` reference values (N), starting at the low level; each hold length is
  // uniform in [min_hold_samples, max_hold_samples], then the level toggles.
  Eigen::VectorXd generate(int samples) const;

  const RandomStepReferenceConfig& config() const { return config_; }

 private:
  RandomStepReferenceConfig config_;
};

// Deterministic zero-mean Gaussian white noise of standard deviation noise_std (Box-Muller).
Eigen::VectorXd white_noise(int samples, double noise_std, std::uint32_t seed);

// Output of a known model for input u driven by seeded white noise e of standard deviation
// noise_std: A y = B u(t-nk) + C e, from rest. noise_std = 0 gives the noise-free response.
IoData simulate_with_white_noise(const PolynomialModel& model, const Eigen::VectorXd& u,
                                 double noise_std, std::uint32_t seed);

}  // namespace testbed::sysid
