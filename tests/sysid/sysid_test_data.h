#pragma once
// Known truths and synthetic experiments shared by the sysid tests.
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "sysid/experiment.h"
#include "sysid/io_data.h"
#include "sysid/polynomial_model.h"

namespace testbed::sysid::test {

constexpr double kThesisSampleTimeS = 0.02;

// Thesis eq. 4.1, the identified IRB120/Optoforce force loop (velocity in, force out):
// A = 1 - 1.295 z^-1 + 0.003601 z^-2 + 0.2912 z^-3, B = 0.09522 z^-2 + 0.04814 z^-3.
// Its poles are 1.00048, 0.7065 and -0.4120: an (all but) integrating loop, as force follows
// the integral of the commanded velocity against a stiff surface.
inline PolynomialModel thesis_force_model(double c1 = 0.0) {
  Eigen::VectorXd a(4), b(2);
  a << 1.0, -1.295, 0.003601, 0.2912;
  b << 0.09522, 0.04814;
  Eigen::VectorXd c = Eigen::VectorXd::Ones(c1 != 0.0 ? 2 : 1);
  if (c1 != 0.0) c(1) = c1;
  return PolynomialModel(a, b, c, /*nk=*/2, kThesisSampleTimeS);
}

// Random steps between -1 and +1 held 1..10 samples (0.02..0.2 s): the thesis's two-level
// random-step experiment, detrended, with holds short enough to excite the fast pole.
inline Eigen::VectorXd random_step_input(int samples, std::uint32_t seed) {
  return RandomStepReference({-1.0, 1.0, 1, 10, seed}).generate(samples);
}

inline IoData thesis_experiment(const PolynomialModel& truth, int samples, double noise_std,
                                std::uint32_t seed) {
  return simulate_with_white_noise(truth, random_step_input(samples, seed), noise_std, seed + 1000);
}

// Output SNR: variance of the noise-free response over variance of the noise's contribution.
inline double output_snr_db(const PolynomialModel& truth, const IoData& data) {
  const Eigen::VectorXd clean = truth.simulate(data.u);
  const Eigen::VectorXd noise = data.y - clean;
  auto variance = [](const Eigen::VectorXd& v) { return (v.array() - v.mean()).square().mean(); };
  return 10.0 * std::log10(variance(clean) / variance(noise));
}

// |estimate - truth| / |truth| per parameter, in percent.
inline Eigen::VectorXd relative_errors_percent(const Eigen::VectorXd& estimate,
                                               const Eigen::VectorXd& truth) {
  return 100.0 * ((estimate - truth).array().abs() / truth.array().abs()).matrix();
}

}  // namespace testbed::sysid::test
