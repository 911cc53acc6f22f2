#include "sysid/closed_loop_identification.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "sysid/experiment.h"
#include "tests/sysid/sysid_test_data.h"

namespace testbed::sysid {
namespace {

constexpr double kTs = test::kThesisSampleTimeS;

// The thesis's experiment (section 4.3.2): a P controller u = kp (r - y) tracks force steps
// between 2 and 6 N, and u (its velocity output) and y are recorded. The plant is the known
// polynomial model, A y = B u(t - nk) + C e, run sample by sample because u depends on y.
IoData closed_loop_experiment(const PolynomialModel& truth, int samples, double kp,
                              double noise_std, std::uint32_t seed) {
  const Eigen::VectorXd r = RandomStepReference({2.0, 6.0, 5, 50, seed}).generate(samples);
  const Eigen::VectorXd e = white_noise(samples, noise_std, seed + 1000);
  IoData data{Eigen::VectorXd::Zero(samples), Eigen::VectorXd::Zero(samples), kTs};
  const Eigen::VectorXd &a = truth.a(), &b = truth.b(), &c = truth.c();
  for (int t = 0; t < samples; ++t) {
    double y = e(t);
    for (int i = 1; i < a.size() && i <= t; ++i) y -= a(i) * data.y(t - i);
    for (int i = 1; i < c.size() && i <= t; ++i) y += c(i) * e(t - i);
    for (int j = 0; j < b.size() && truth.nk() + j <= t; ++j) {
      y += b(j) * data.u(t - truth.nk() - j);
    }
    data.y(t) = y;
    data.u(t) = kp * (r(t) - y);
  }
  return data;
}

IdentificationReport timed_identification(const IoData& data, const IdentificationOptions& options,
                                          const char* label) {
  const auto start = std::chrono::steady_clock::now();
  IdentificationReport report = identify_force_loop(data.u, data.y, data.sample_time_s, options);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  fmt::print("{}: {} samples ({} / {}), {:.3f} s\n", label, data.samples(),
             report.estimation_samples, report.validation_samples, elapsed.count());
  for (const FamilyIdentification& f : report.families) {
    fmt::print(
        "  {:<5} {} of {}: fit est {:.4f} / {:.6f} %, val {:.4f} / {:.6f} % (free run / 1-step), "
        "white {}, uncorrelated {}\n",
        to_string(f.family), f.model.orders().to_string(), f.structures_searched,
        f.estimation_fit.simulation_percent, f.estimation_fit.one_step_percent,
        f.validation_fit.simulation_percent, f.validation_fit.one_step_percent,
        f.validation_residuals.residuals_white,
        f.validation_residuals.residuals_uncorrelated_with_input);
  }
  return report;
}

void print_parameters(const PolynomialModel& model, const PolynomialModel& truth) {
  const Eigen::VectorXd estimate = model.parameters();
  const Eigen::VectorXd errors = test::relative_errors_percent(estimate, truth.parameters());
  std::string text = "  parameters (error):";
  for (Eigen::Index i = 0; i < estimate.size(); ++i) {
    text += fmt::format(" {:.6g} ({:.3f} %)", estimate(i), errors(i));
  }
  fmt::print("{}\n", text);
}

// The thesis's full ARX grid (na 2..5, nb 1..3, nk 0..2: 36 structures) on data from its own
// model. The near-zero a2 = 0.003601 needs an almost noise-free record to be held to 2 %
// (see arx_test.cc), hence the 1e-5 N noise.
TEST(IdentifyForceLoop, FullArxSearchRecoversTheThesisModel) {
  const PolynomialModel truth = test::thesis_force_model();
  const IoData data = test::thesis_experiment(truth, 8000, 1e-5, 61);
  IdentificationOptions options;
  options.families = {ModelFamily::kArx};
  const IdentificationReport report = timed_identification(data, options, "ARX, thesis model");
  ASSERT_EQ(report.families.size(), 1u);
  const FamilyIdentification& arx = report.families.front();
  print_parameters(arx.model, truth);
  EXPECT_EQ(arx.structures_searched, 36);
  EXPECT_EQ(arx.model.orders(), (ModelOrders{3, 2, 0, 2}));
  ASSERT_EQ(arx.model.parameters().size(), truth.parameters().size());
  const Eigen::VectorXd errors =
      test::relative_errors_percent(arx.model.parameters(), truth.parameters());
  for (Eigen::Index i = 0; i < errors.size(); ++i) EXPECT_LT(errors(i), 2.0) << "parameter " << i;
  EXPECT_GT(arx.validation_fit.simulation_percent, 90.0);
  EXPECT_GT(arx.validation_fit.one_step_percent, 90.0);
  EXPECT_TRUE(arx.validation_residuals.passes());
  EXPECT_EQ(arx.validation_residuals.max_lag, 25);
  EXPECT_EQ(arx.validation_residuals.residual_autocorrelation.size(), 26);
  EXPECT_EQ(arx.validation_residuals.input_residual_crosscorrelation.size(), 26);
  EXPECT_EQ(arx.ranking.size(), 10u);
  EXPECT_EQ(arx.ranking.front().orders, arx.model.orders());
}

// The thesis's own setting: u is the controller's output, so it carries the loop's reaction to
// the noise. The direct method still finds the plant (the true structure is in the grid and
// the loop has a two-sample delay). The same record with y's 4 N mean removed does not: the
// offset enters every equation as A(1) c (see IdentificationOptions::mean_removal).
TEST(IdentifyForceLoop, ClosedLoopRecordGivesTheThesisStructureWithoutMeanRemoval) {
  const PolynomialModel truth = test::thesis_force_model();
  const IoData data = closed_loop_experiment(truth, 6000, 2.0, 1e-3, 71);
  fmt::print("closed loop: y in [{:.2f}, {:.2f}] N, mean {:.3f} N; u mean {:.2e}\n",
             data.y.minCoeff(), data.y.maxCoeff(), data.y.mean(), data.u.mean());
  IdentificationOptions options;
  options.families = {ModelFamily::kArx};
  const IdentificationReport report = timed_identification(data, options, "ARX, closed loop");
  const FamilyIdentification& arx = report.families.front();
  print_parameters(arx.model, truth);
  EXPECT_EQ(arx.model.orders(), (ModelOrders{3, 2, 0, 2}));
  EXPECT_GT(arx.validation_fit.simulation_percent, 90.0);
  EXPECT_TRUE(arx.validation_residuals.passes());

  options.mean_removal = MeanRemoval::kOutput;
  const IdentificationReport detrended =
      timed_identification(data, options, "ARX, closed loop, output mean removed");
  EXPECT_NEAR(detrended.output_offset_n, data.y.head(detrended.estimation_samples).mean(), 1e-12);
  EXPECT_FALSE(detrended.families.front().validation_residuals.residuals_white);
  EXPECT_LT(detrended.families.front().validation_fit.simulation_percent,
            arx.validation_fit.simulation_percent);
}

// The full grid of both families (108 structures) on force-loop data whose noise is coloured,
// C = 1 - 0.7 z^-1. ARX cannot whiten it, ARMAX finds the true structure. The free-run fit is
// not asserted: it ignores the noise model, and the two families' fits differ by a fraction of
// a point, either way round depending on the seed. The one-step prediction uses the noise model
// and always favours ARMAX; the residual test separates them, and picks the family.
TEST(IdentifyForceLoop, ArmaxWinsWhenTheNoiseIsColoured) {
  const PolynomialModel truth = test::thesis_force_model(-0.7);
  const IoData data = test::thesis_experiment(truth, 6000, 1e-3, 201);
  const IdentificationReport report =
      timed_identification(data, {}, "ARX + ARMAX, C = 1 - 0.7 q^-1");
  ASSERT_EQ(report.families.size(), 2u);
  const FamilyIdentification& arx = report.families[0];
  const FamilyIdentification& armax = report.families[1];
  ASSERT_EQ(arx.family, ModelFamily::kArx);
  ASSERT_EQ(armax.family, ModelFamily::kArmax);
  print_parameters(armax.model, truth);
  EXPECT_EQ(arx.structures_searched, 36);
  EXPECT_EQ(armax.structures_searched, 72);
  EXPECT_EQ(armax.model.orders(), (ModelOrders{3, 2, 1, 2}));
  ASSERT_EQ(armax.model.c().size(), 2);
  EXPECT_NEAR(armax.model.c()(1), -0.7, 0.035);
  EXPECT_TRUE(armax.validation_residuals.passes());
  EXPECT_FALSE(arx.validation_residuals.residuals_white);
  EXPECT_GT(armax.validation_fit.one_step_percent, arx.validation_fit.one_step_percent);
  EXPECT_GT(armax.validation_fit.simulation_percent, 90.0);
  EXPECT_EQ(report.best_family, 1);
  EXPECT_EQ(armax.ranking.size(), 10u);
  for (const OrderSearchRow& row : armax.ranking) EXPECT_GE(row.orders.nc, 1);
  for (const OrderSearchRow& row : arx.ranking) EXPECT_EQ(row.orders.nc, 0);
}

TEST(IdentifyForceLoop, OffsetsAreTheEstimationMeansAndApplyToTheValidationRecord) {
  const IoData data = test::thesis_experiment(test::thesis_force_model(), 1000, 1e-3, 81);
  IdentificationOptions options;
  options.families = {ModelFamily::kArx};
  options.search.na_min = options.search.na_max = 3;
  options.mean_removal = MeanRemoval::kInputAndOutput;
  const IdentificationReport report = identify_force_loop(data.u, data.y, kTs, options);
  EXPECT_EQ(report.estimation_samples, 600);
  EXPECT_EQ(report.validation_samples, 400);
  EXPECT_NEAR(report.input_offset, data.u.head(600).mean(), 1e-12);
  EXPECT_NEAR(report.output_offset_n, data.y.head(600).mean(), 1e-12);
  const IoData validation = validation_record(report, data.u, data.y);
  ASSERT_EQ(validation.samples(), 400);
  EXPECT_DOUBLE_EQ(validation.u(0), data.u(600) - report.input_offset);
  EXPECT_DOUBLE_EQ(validation.y(399), data.y(999) - report.output_offset_n);
  EXPECT_THROW(validation_record(report, data.u.head(999), data.y.head(999)),
               std::invalid_argument);
}

void expect_rejected(const Eigen::VectorXd& u, const Eigen::VectorXd& y, double ts_s,
                     const IdentificationOptions& options, const std::string& message_part) {
  try {
    identify_force_loop(u, y, ts_s, options);
    ADD_FAILURE() << "accepted; expected an error mentioning '" << message_part << "'";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(message_part), std::string::npos) << error.what();
  }
}

TEST(IdentifyForceLoop, RejectsBadInput) {
  const IoData data = test::thesis_experiment(test::thesis_force_model(), 600, 1e-3, 91);
  const Eigen::VectorXd& u = data.u;
  const Eigen::VectorXd& y = data.y;
  const IdentificationOptions defaults;
  expect_rejected(u, y.head(599), kTs, defaults, "u has 600 samples but y has 599");
  expect_rejected(u.head(200), y.head(200), kTs, defaults, "needs at least 102");
  Eigen::VectorXd bad = y;
  bad(17) = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(u, bad, kTs, defaults, "non-finite sample at index 17");
  bad = u;
  bad(3) = std::numeric_limits<double>::infinity();
  expect_rejected(bad, y, kTs, defaults, "non-finite sample at index 3");
  expect_rejected(u, y, 0.0, defaults, "sample time");
  expect_rejected(u, y, -0.02, defaults, "sample time");
  expect_rejected(u, y, std::numeric_limits<double>::quiet_NaN(), defaults, "sample time");
  expect_rejected(Eigen::VectorXd::Constant(600, 0.5), y, kTs, defaults, "u is constant");
  expect_rejected(u, Eigen::VectorXd::Constant(600, 4.0), kTs, defaults, "y is constant");

  IdentificationOptions options;
  options.estimation_fraction = 1.0;
  expect_rejected(u, y, kTs, options, "estimation_fraction");
  options = {};
  options.families = {};
  expect_rejected(u, y, kTs, options, "no model family");
  options.families = {ModelFamily::kArx, ModelFamily::kArx};
  expect_rejected(u, y, kTs, options, "requested twice");
  options = {};
  options.search.nc_max = 0;
  expect_rejected(u, y, kTs, options, "nc_max >= 1");
  options = {};
  options.search.nb_min = 3;
  options.search.nb_max = 1;
  EXPECT_THROW(identify_force_loop(u, y, kTs, options), std::invalid_argument);
}

TEST(IdentifyForceLoop, MinimumSamplesFollowTheLargestProblem) {
  IdentificationOptions options;
  EXPECT_EQ(minimum_samples_per_part(options), 102);
  options.families = {ModelFamily::kArx};
  // ARX alone: 5 lags, then 2 x 25 residual lags.
  EXPECT_EQ(minimum_samples_per_part(options), 55);
}

}  // namespace
}  // namespace testbed::sysid
