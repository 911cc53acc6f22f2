#include "sysid/validation.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "sysid/armax.h"
#include "sysid/arx.h"
#include "tests/sysid/sysid_test_data.h"

namespace testbed::sysid {
namespace {

constexpr double kNoiseStd = 1e-3;

void print_analysis(const char* label, const ResidualAnalysis& r) {
  fmt::print(
      "{}: N {}, bound {:.4f}, auto exceedances {}/{}, cross exceedances {}/{}, allowed {}, "
      "Q {:.1f} (threshold {:.1f}), white {}, uncorrelated {}\n",
      label, r.samples, r.confidence_bound, r.autocorrelation_exceedances, r.max_lag,
      r.crosscorrelation_exceedances, r.max_lag + 1, r.allowed_exceedances, r.portmanteau_statistic,
      r.portmanteau_threshold, r.residuals_white, r.residuals_uncorrelated_with_input);
}

TEST(Validation, FitPercentIsTheNormalisedRmseFit) {
  Eigen::VectorXd y(4), y_model(4);
  y << 1.0, 2.0, 3.0, 4.0;
  EXPECT_DOUBLE_EQ(fit_percent(y, y), 100.0);
  EXPECT_NEAR(fit_percent(y, Eigen::VectorXd::Constant(4, 2.5)), 0.0, 1e-12);
  y_model << 1.0, 2.0, 3.0, 5.0;  // ||y - y_model|| = 1, ||y - mean|| = sqrt(5)
  EXPECT_NEAR(fit_percent(y, y_model), 100.0 * (1.0 - 1.0 / std::sqrt(5.0)), 1e-12);
  EXPECT_THROW(fit_percent(y, y_model, 3), std::invalid_argument);  // one sample: no spread
}

TEST(Validation, TrueOrderModelResidualsAreWhiteAndIndependentOfTheInput) {
  const PolynomialModel truth = test::thesis_force_model();
  const IoData estimation = test::thesis_experiment(truth, 4000, kNoiseStd, 41);
  const IoData validation = test::thesis_experiment(truth, 2000, kNoiseStd, 42);
  const PolynomialModel model = ArxEstimator({3, 2, 0, 2}).fit(estimation);
  const ResidualAnalysis analysis = analyse_residuals(model, validation, 25);
  print_analysis("ARX [3 2 0 2]", analysis);
  EXPECT_NEAR(analysis.confidence_bound, 2.58 / std::sqrt(1997.0), 1e-12);
  EXPECT_EQ(analysis.allowed_exceedances, 2);
  EXPECT_DOUBLE_EQ(analysis.residual_autocorrelation(0), 1.0);
  EXPECT_TRUE(analysis.residuals_white);
  EXPECT_TRUE(analysis.residuals_uncorrelated_with_input);
  EXPECT_TRUE(analysis.passes());
}

TEST(Validation, UnderFittedModelFailsTheResidualTests) {
  const PolynomialModel truth = test::thesis_force_model();
  const IoData estimation = test::thesis_experiment(truth, 4000, kNoiseStd, 41);
  const IoData validation = test::thesis_experiment(truth, 2000, kNoiseStd, 42);
  const PolynomialModel model = ArxEstimator({1, 2, 0, 2}).fit(estimation);
  const ResidualAnalysis analysis = analyse_residuals(model, validation, 25);
  print_analysis("ARX [1 2 0 2]", analysis);
  EXPECT_FALSE(analysis.residuals_white);
  EXPECT_FALSE(analysis.residuals_uncorrelated_with_input);
  EXPECT_FALSE(analysis.passes());
}

TEST(Validation, ArxResidualsOnArmaxDataAreColouredButPemResidualsAreWhite) {
  const PolynomialModel truth = test::thesis_force_model(0.5);
  const IoData estimation = test::thesis_experiment(truth, 4000, kNoiseStd, 43);
  const IoData validation = test::thesis_experiment(truth, 2000, kNoiseStd, 44);
  const ResidualAnalysis arx =
      analyse_residuals(ArxEstimator({3, 2, 0, 2}).fit(estimation), validation);
  const ResidualAnalysis pem =
      analyse_residuals(ArmaxEstimator({3, 2, 1, 2}).fit(estimation), validation);
  print_analysis("ARX [3 2 0 2] on C data", arx);
  print_analysis("PEM [3 2 1 2] on C data", pem);
  EXPECT_FALSE(arx.residuals_white);
  EXPECT_TRUE(pem.residuals_white);
}

}  // namespace
}  // namespace testbed::sysid
