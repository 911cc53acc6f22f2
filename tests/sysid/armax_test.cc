#include "sysid/armax.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "sysid/arx.h"
#include "tests/sysid/sysid_test_data.h"

namespace testbed::sysid {
namespace {

constexpr int kEstimationSamples = 10000;  // 200 s at 0.02 s
constexpr double kC1 = 0.5;                // C = 1 + 0.5 z^-1

void print_errors(const char* label, const Eigen::VectorXd& estimate,
                  const Eigen::VectorXd& truth) {
  const Eigen::VectorXd errors = test::relative_errors_percent(estimate, truth);
  std::string text = fmt::format("{}:", label);
  for (Eigen::Index i = 0; i < errors.size(); ++i) {
    text += fmt::format(" {:.6g} ({:.3f} %)", estimate(i), errors(i));
  }
  fmt::print("{}\n", text);
}

// Coloured equation error C e makes least squares biased (y(t-1) correlates with c1 e(t-1));
// PEM with the C polynomial is consistent. a2 is excluded here for the conditioning reason
// given in arx_test.cc; the next test includes it at high SNR.
TEST(ArmaxEstimator, PemRecoversTheArmaxTruthWhereArxIsBiased) {
  const PolynomialModel truth = test::thesis_force_model(kC1);
  const IoData data = test::thesis_experiment(truth, kEstimationSamples, 1e-3, 31);
  fmt::print("noise std 1e-3, N {}, output SNR {:.1f} dB\n", kEstimationSamples,
             test::output_snr_db(truth, data));
  ArmaxFitReport report;
  const PolynomialModel pem = ArmaxEstimator({3, 2, 1, 2}).fit(data, &report);
  const PolynomialModel arx = ArxEstimator({3, 2, 0, 2}).fit(data);
  fmt::print("PEM iterations {}, loss {:.6g} -> {:.6g}\n", report.iterations, report.initial_loss,
             report.final_loss);
  print_errors("PEM [a1 a2 a3 b0 b1 c1]", pem.parameters(), truth.parameters());
  print_errors("ARX [a1 a2 a3 b0 b1]   ", arx.parameters(), truth.parameters().head(5));
  EXPECT_TRUE(report.converged);
  const Eigen::VectorXd pem_errors =
      test::relative_errors_percent(pem.parameters(), truth.parameters());
  const Eigen::VectorXd arx_errors =
      test::relative_errors_percent(arx.parameters(), truth.parameters().head(5));
  double pem_worst = 0.0, arx_worst = 0.0;
  for (int i : {0, 2, 3, 4}) {
    EXPECT_LT(pem_errors(i), 5.0) << "parameter " << i;
    pem_worst = std::max(pem_worst, pem_errors(i));
    arx_worst = std::max(arx_worst, arx_errors(i));
  }
  EXPECT_LT(pem_errors(5), 5.0) << "c1";
  EXPECT_GT(arx_worst, 3.0);
  EXPECT_GT(arx_worst, 5.0 * pem_worst);
  EXPECT_LT(max_root_modulus(pem.c()), 1.0);
  EXPECT_NEAR(pem.noise_variance(), 1e-6, 0.05e-6);
}

TEST(ArmaxEstimator, PemRecoversEveryArmaxCoefficientWithinFivePercentAtHighSnr) {
  const PolynomialModel truth = test::thesis_force_model(kC1);
  const IoData data = test::thesis_experiment(truth, kEstimationSamples, 1e-5, 32);
  fmt::print("noise std 1e-5, N {}, output SNR {:.1f} dB\n", kEstimationSamples,
             test::output_snr_db(truth, data));
  const PolynomialModel pem = ArmaxEstimator({3, 2, 1, 2}).fit(data);
  print_errors("PEM [a1 a2 a3 b0 b1 c1]", pem.parameters(), truth.parameters());
  const Eigen::VectorXd errors =
      test::relative_errors_percent(pem.parameters(), truth.parameters());
  for (Eigen::Index i = 0; i < errors.size(); ++i) EXPECT_LT(errors(i), 5.0) << "parameter " << i;
}

TEST(ArmaxEstimator, SecondOrderCIsRecoveredAndKeptMinimumPhase) {
  // C = 1 - 0.6 z^-1 + 0.25 z^-2: complex roots of modulus 0.5.
  const PolynomialModel base = test::thesis_force_model();
  Eigen::VectorXd c(3);
  c << 1.0, -0.6, 0.25;
  const PolynomialModel truth(base.a(), base.b(), c, 2, base.sample_time_s());
  const IoData data = test::thesis_experiment(truth, 5000, 1e-3, 33);
  const PolynomialModel pem = ArmaxEstimator({3, 2, 2, 2}).fit(data);
  print_errors("PEM c", pem.c().tail(2), c.tail(2));
  EXPECT_NEAR(pem.c()(1), -0.6, 0.05);
  EXPECT_NEAR(pem.c()(2), 0.25, 0.05);
  EXPECT_LT(max_root_modulus(pem.c()), 1.0);
}

TEST(ArmaxEstimator, NcZeroReducesToArx) {
  const PolynomialModel truth = test::thesis_force_model();
  const IoData data = test::thesis_experiment(truth, 2000, 1e-3, 34);
  const PolynomialModel pem = ArmaxEstimator({3, 2, 0, 2}).fit(data);
  const PolynomialModel arx = ArxEstimator({3, 2, 0, 2}).fit(data);
  EXPECT_EQ(pem.parameters(), arx.parameters());
}

TEST(ArmaxEstimator, PemDoesNotIncreaseTheLossOfItsStart) {
  const PolynomialModel truth = test::thesis_force_model(kC1);
  const IoData data = test::thesis_experiment(truth, 3000, 1e-3, 35);
  ArmaxFitReport report;
  ArmaxEstimator({2, 2, 2, 1}).fit(data, &report);  // deliberately wrong orders
  EXPECT_LE(report.final_loss, report.initial_loss);
}

}  // namespace
}  // namespace testbed::sysid
