#include "controllers/force/lqg.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

#include "tests/force_control/force_sim.h"

namespace testbed::controllers::force {
namespace {

using test::ContactPlant;

double step5(double) { return 5.0; }

LqgWeights si_weights() {
  LqgWeights w;
  w.output_weight = 1.0;
  w.integral_weight = 0.5;
  w.input_weight = 3e4;
  w.process_noise = 1e-4;
  w.measurement_noise_N2 = 0.01;
  return w;
}

DiscreteModel nominal_model(double rate) {
  return make_contact_servo_model(test::kSeriesStiffness_N_m, 10.0, 0.02, 1, 1.0 / rate);
}

TEST(Lqg, DareResidualsAreTiny) {
  for (double rate : {50.0, 250.0}) {
    const Lqg lqg = design_lqg(nominal_model(rate), si_weights());
    const LqgDesign& d = lqg.design();
    std::printf(
        "[metrics] LQG %g Hz: LQR DARE %d doublings, residual %.2e (rel %.2e); Kalman %d, "
        "%.2e (rel %.2e)\n",
        rate, d.lqr.iterations, d.lqr.residual, d.lqr.relative_residual, d.kalman.iterations,
        d.kalman.residual, d.kalman.relative_residual);
    EXPECT_TRUE(d.lqr.converged);
    EXPECT_TRUE(d.kalman.converged);
    // README ("Parts"): relative residual 1e-16 (1.5e-16 and 5e-18 measured).
    EXPECT_LT(d.lqr.relative_residual, 1e-14);
    EXPECT_LT(d.kalman.relative_residual, 1e-14);
  }
}

TEST(Lqg, DoublingMatchesPlainRiccatiRecursion) {
  Eigen::MatrixXd A(2, 2), B(2, 1), Q(2, 2), R(1, 1);
  A << 1.0, 0.1, 0.0, 0.9;
  B << 0.0, 0.1;
  Q << 1.0, 0.0, 0.0, 0.1;
  R << 0.5;
  const DareResult sda = solve_dare(A, B, Q, R);
  Eigen::MatrixXd X = Q;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::MatrixXd S = R + B.transpose() * X * B;
    X = A.transpose() * X * A - A.transpose() * X * B * S.inverse() * B.transpose() * X * A + Q;
  }
  EXPECT_LT((sda.X - X).cwiseAbs().maxCoeff(), 1e-9 * X.cwiseAbs().maxCoeff());
  EXPECT_LT(sda.residual, 1e-10);
  // The closed loop A - B K is stable.
  const Eigen::MatrixXd Acl = A - B * sda.K;
  EXPECT_LT(Acl.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
}

TEST(Lqg, StepOnSeriesContact) {
  const test::PublishedStep want[2] = {{0.163, 6.85, 2.380}, {0.169, 5.58, 2.092}};
  int i = 0;
  for (double rate : {50.0, 250.0}) {
    Lqg lqg = design_lqg(nominal_model(rate), si_weights());
    ContactPlant plant({}, 1.0 / rate);
    const test::Trace tr = test::simulate(lqg, plant, step5, 5.0, 1.0 / rate);
    const analysis::StepMetrics m = test::step_metrics(tr, 0.0, 5.0);
    test::print_metrics("LQG, Ke 1818, " + std::to_string(int(rate)) + " Hz", m);
    EXPECT_TRUE(test::settled(m, 3.0));
    test::expect_step_metrics(m, want[i++], 1.0 / rate, std::to_string(int(rate)) + " Hz");
  }
}

TEST(Lqg, OnThesisArxModel) {
  // Table 3.1 (retuned LQG on the identified model): rise 0.07 s, OS 9 %, ts2 0.3 s. These
  // weights (the thesis's are not printed) give its overshoot within 0.7 %, but a slower rise
  // (0.103 s) and a long 2 % tail (1.74 s): a slow integral mode. Held at what they give.
  const DiscreteModel arx =
      make_arx_model({-1.295, 0.003601, 0.2912}, {0.0, 0.09522, 0.04814}, 0.02);
  LqgWeights w;
  w.output_weight = 1.0;
  w.integral_weight = 1.0;
  w.input_weight = 0.5;
  w.process_noise = 1.0;
  LqgLimits lim{-1e3, 1e3};
  Lqg lqg = design_lqg(arx, w, lim);
  test::ArxPlant plant;
  const test::Trace tr = test::simulate(lqg, plant, step5, 5.0, 0.02);
  const analysis::StepMetrics m = test::step_metrics(tr, 0.0, 5.0);
  test::print_metrics("LQG on ARX eq4.1 (50 Hz)", m);
  EXPECT_TRUE(test::settled(m, 3.0));
  test::expect_step_metrics(m, {0.103, 9.65, 1.740}, 0.02, "LQG on ARX eq. 4.1");
  EXPECT_NEAR(m.overshoot_percent, 9.0, 1.0);  // the thesis's 9 %
}

}  // namespace
}  // namespace testbed::controllers::force
