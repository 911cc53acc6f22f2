#include "sysid/arx.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "sysid/validation.h"
#include "tests/sysid/sysid_test_data.h"

namespace testbed::sysid {
namespace {

constexpr int kEstimationSamples = 4000;  // 80 s at 0.02 s
const ModelOrders kThesisOrders{3, 2, 0, 2};

void print_errors(const char* label, const Eigen::VectorXd& estimate,
                  const Eigen::VectorXd& truth) {
  const Eigen::VectorXd errors = test::relative_errors_percent(estimate, truth);
  std::string text = fmt::format("{}:", label);
  for (Eigen::Index i = 0; i < errors.size(); ++i) {
    text += fmt::format(" {:.6g} ({:.3f} %)", estimate(i), errors(i));
  }
  fmt::print("{}\n", text);
}

TEST(ArxEstimator, NoiseFreeDataGivesTheThesisModelExactly) {
  const PolynomialModel truth = test::thesis_force_model();
  const IoData data = test::thesis_experiment(truth, 1000, 0.0, 21);
  const PolynomialModel model = ArxEstimator(kThesisOrders).fit(data);
  EXPECT_LT((model.parameters() - truth.parameters()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(model.noise_variance(), 1e-20);
}

// The near-zero a2 = 0.003601 sits on a nearly collinear direction (A(1) = -0.0002, a pole at
// 1.00048): its standard error at this N is ~1.7e-3 per 1e-3 of noise, so a 2 % bound on it
// (7.2e-5 absolute) needs an almost noise-free record. The other four coefficients are well
// determined; the next test holds them to 2 % at realistic noise.
TEST(ArxEstimator, RecoversEveryThesisCoefficientWithinTwoPercentAtHighSnr) {
  const PolynomialModel truth = test::thesis_force_model();
  const IoData data = test::thesis_experiment(truth, kEstimationSamples, 1e-5, 22);
  const PolynomialModel model = ArxEstimator(kThesisOrders).fit(data);
  fmt::print("noise std 1e-5, N {}, output SNR {:.1f} dB\n", kEstimationSamples,
             test::output_snr_db(truth, data));
  print_errors("ARX [a1 a2 a3 b0 b1]", model.parameters(), truth.parameters());
  const Eigen::VectorXd errors =
      test::relative_errors_percent(model.parameters(), truth.parameters());
  for (Eigen::Index i = 0; i < errors.size(); ++i) EXPECT_LT(errors(i), 2.0) << "parameter " << i;
  EXPECT_NEAR(model.noise_variance(), 1e-10, 1e-11);
}

TEST(ArxEstimator, RecoversTheWellConditionedCoefficientsWithinTwoPercentAtModerateNoise) {
  const PolynomialModel truth = test::thesis_force_model();
  const IoData data = test::thesis_experiment(truth, kEstimationSamples, 1e-3, 23);
  const PolynomialModel model = ArxEstimator(kThesisOrders).fit(data);
  fmt::print("noise std 1e-3, N {}, output SNR {:.1f} dB\n", kEstimationSamples,
             test::output_snr_db(truth, data));
  print_errors("ARX [a1 a2 a3 b0 b1]", model.parameters(), truth.parameters());
  const Eigen::VectorXd errors =
      test::relative_errors_percent(model.parameters(), truth.parameters());
  for (int i : {0, 2, 3, 4}) EXPECT_LT(errors(i), 2.0) << "parameter " << i;
  EXPECT_LT(std::abs(model.a()(2) - truth.a()(2)), 0.01);  // a2 only to its standard error
  // The static-gain direction A(1), the sum the data do pin down, stays near -0.0002.
  EXPECT_NEAR(model.a().sum(), truth.a().sum(), 2e-4);
}

TEST(ArxEstimator, NoiseFreeValidationFitIsNearOneHundredPercent) {
  const PolynomialModel truth = test::thesis_force_model();
  const IoData estimation = test::thesis_experiment(truth, kEstimationSamples, 1e-3, 24);
  const IoData validation = test::thesis_experiment(truth, 2000, 0.0, 25);
  const PolynomialModel model = ArxEstimator(kThesisOrders).fit(estimation);
  const double fit = model_fit_percent(model, validation);
  fmt::print("noise-free validation fit {:.4f} %\n", fit);
  EXPECT_GT(fit, 99.0);
  EXPECT_GT(model_fit_percent(truth, validation), 99.9999);
}

TEST(ArxEstimator, RejectsAnMaPolynomialAndTooShortRecords) {
  EXPECT_THROW(ArxEstimator({3, 2, 1, 2}), std::invalid_argument);
  const IoData tiny = test::thesis_experiment(test::thesis_force_model(), 6, 0.0, 26);
  EXPECT_THROW(ArxEstimator(kThesisOrders).fit(tiny), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::sysid
