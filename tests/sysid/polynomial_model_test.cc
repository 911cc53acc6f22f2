#include "sysid/polynomial_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/sysid/sysid_test_data.h"

namespace testbed::sysid {
namespace {

TEST(PolynomialModel, ParametersRoundTripThroughTheEstimatorLayout) {
  const PolynomialModel model = test::thesis_force_model(0.5);
  EXPECT_EQ(model.orders(), (ModelOrders{3, 2, 1, 2}));
  const PolynomialModel copy =
      PolynomialModel::from_parameters(model.orders(), model.parameters(), 0.02);
  EXPECT_EQ(copy.parameters(), model.parameters());
  EXPECT_EQ(model.orders().startup_samples(), 3);
}

TEST(PolynomialModel, ThesisModelHasItsNearIntegratorPole) {
  EXPECT_NEAR(max_root_modulus(test::thesis_force_model().a()), 1.00048, 1e-5);
}

TEST(PolynomialModel, PredictionErrorsOfTheTrueModelAreTheDrivingNoise) {
  const PolynomialModel truth = test::thesis_force_model(0.5);
  const IoData data = test::thesis_experiment(truth, 500, 0.1, 3);
  const Eigen::VectorXd e = white_noise(500, 0.1, 1003);
  const Eigen::VectorXd eps = truth.prediction_errors(data.u, data.y);
  // The unknown start decays as (-0.5)^t through 1/C.
  EXPECT_LT((eps - e).tail(400).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(PolynomialModel, OneStepPredictionIsOutputMinusPredictionError) {
  const PolynomialModel truth = test::thesis_force_model(0.5);
  const IoData data = test::thesis_experiment(truth, 300, 0.1, 4);
  const Eigen::VectorXd y_hat = truth.predict(data.u, data.y, 1);
  const Eigen::VectorXd eps = truth.prediction_errors(data.u, data.y);
  EXPECT_LT((data.y - eps - y_hat).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(PolynomialModel, PredictionHorizonBeyondTheRecordIsTheFreeRunSimulation) {
  const PolynomialModel truth = test::thesis_force_model();
  const IoData data = test::thesis_experiment(truth, 200, 0.05, 5);
  EXPECT_EQ(truth.predict(data.u, data.y, 1000), truth.simulate_from(data.u, data.y));
  // A long finite horizon converges towards the simulation as the noise memory fades.
  const Eigen::VectorXd y_hat_5 = truth.predict(data.u, data.y, 5);
  const Eigen::VectorXd y_hat_1 = truth.predict(data.u, data.y, 1);
  EXPECT_GT((y_hat_5 - data.y).norm(), (y_hat_1 - data.y).norm());
}

TEST(PolynomialModel, NoiseFreeSimulationFromDataReproducesTheData) {
  const PolynomialModel truth = test::thesis_force_model();
  const IoData data = test::thesis_experiment(truth, 500, 0.0, 6);
  EXPECT_LT((truth.simulate_from(data.u, data.y) - data.y).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(PolynomialModel, StabilisationReflectsRootsIntoTheUnitCircle) {
  Eigen::VectorXd c(3);
  c << 1.0, -2.5, 1.0;  // roots 2 and 0.5
  const Eigen::VectorXd stable = stabilised_monic_polynomial(c, 0.99);
  Eigen::VectorXd expected(3);
  expected << 1.0, -1.0, 0.25;  // roots 0.5 and 0.5
  EXPECT_LT((stable - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(max_root_modulus(stable), 1.0);
}

}  // namespace
}  // namespace testbed::sysid
