#include "controllers/force/impedance_rls.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/force_control/force_sim.h"

namespace testbed::controllers::force {
namespace {

using test::ContactPlant;
using test::ContactPlantParams;

double step5(double) { return 5.0; }
double square_wave(double t) { return std::fmod(t, 2.0) < 1.0 ? 6.0 : 1.0; }  // 0.5 Hz, 1 <-> 6 N

TEST(ImpedanceRls, StepOnSeriesContact) {
  // Pole placement makes the response the same at both rates (w 10 rad/s, zeta 1).
  const test::PublishedStep want[2] = {{0.350, 0.36, 0.580}, {0.347, 0.21, 0.588}};
  int i = 0;
  for (double rate : {50.0, 250.0}) {
    ImpedanceRls ctrl({});
    ContactPlant plant({}, 1.0 / rate);
    const test::Trace tr = test::simulate(ctrl, plant, step5, 4.0, 1.0 / rate);
    const analysis::StepMetrics m = test::step_metrics(tr, 0.0, 5.0);
    test::print_metrics("Impedance+RLS w 10, Ke 1818, " + std::to_string(int(rate)) + " Hz", m);
    EXPECT_TRUE(test::settled(m, 1.5));
    test::expect_step_metrics(m, want[i++], 1.0 / rate, std::to_string(int(rate)) + " Hz");
    std::printf("[metrics]   Ke_hat %.1f N/m  De_hat %.2f N s/m\n", ctrl.stiffness_estimate_N_m(),
                ctrl.damping_estimate_N_s_m());
  }
}

TEST(ImpedanceRls, ThesisSimulationPlantK150D5PolesAtMinus5) {
  // Sec. 3.3.1: poles at -5, K = 150, D = 5; Table 3.1 "adaptive": rise 0.65 s, OS < 2 %,
  // ts2 1.15 s (with filters and noise). Ideal servo, 50 Hz, no filters here.
  ImpedanceRlsParams p;
  p.omega_rad_s = 5.0;
  p.initial_theta = {150.0, 5.0, 0.0};
  ImpedanceRls ctrl(p);
  ContactPlantParams cp;
  cp.stiffness_N_m = 150.0;
  cp.damping_N_s_m = 5.0;
  cp.servo_time_constant_s = 0.0;
  cp.delay_samples = 0;
  ContactPlant plant(cp, 0.02);
  const test::Trace tr = test::simulate(ctrl, plant, step5, 5.0, 0.02);
  const analysis::StepMetrics m = test::step_metrics(tr, 0.0, 5.0);
  test::print_metrics("Impedance w 5 on K150 D5 (thesis sim plant)", m);
  // Critically damped double pole at -5 with the zero at -Ke/De = -30:
  //   F(t)/F_r = 1 - exp(-5 t) (1 + 25/6 t),
  // whose 10-90 % rise is 0.666 s and 2 % settling 1.131 s (bisection below); the thesis has
  // 0.65 s and 1.15 s. The 50 Hz loop lags it by about 10 % (0.736 s, 1.24 s): held there.
  const auto continuous = [](double t) {
    return 1.0 - std::exp(-5.0 * t) * (1.0 + 25.0 / 6.0 * t);
  };
  const auto crossing = [&](double level) {
    double lo = 0.0, hi = 5.0;
    for (int k = 0; k < 60; ++k) (continuous(0.5 * (lo + hi)) < level ? lo : hi) = 0.5 * (lo + hi);
    return lo;
  };
  const double rise_continuous_s = crossing(0.9) - crossing(0.1);
  EXPECT_NEAR(rise_continuous_s, 0.666, 1e-3);
  EXPECT_NEAR(m.rise_time_10_90_s, rise_continuous_s, 0.12 * rise_continuous_s);
  test::expect_step_metrics(m, {0.736, 0.0, 1.240}, 0.02, "impedance on K150 D5");
}

TEST(ImpedanceRls, EstimatesConvergeWithPersistentExcitation) {
  for (double rate : {250.0, 50.0}) {
    for (double lambda : {1.0, 0.9995}) {
      ContactPlantParams cp;
      cp.damping_N_s_m = 30.0;
      cp.noise_std_N = 0.1;  // variance 0.01 N^2
      cp.seed = 7;
      ContactPlant plant(cp, 1.0 / rate);
      ImpedanceRlsParams p;
      p.omega_rad_s = 15.0;
      p.forgetting_factor = lambda;
      p.initial_theta = {1000.0, 5.0, 0.0};
      ImpedanceRls ctrl(p);
      test::simulate(ctrl, plant, square_wave, 40.0, 1.0 / rate);
      const double ke_err = ctrl.stiffness_estimate_N_m() / cp.stiffness_N_m - 1.0;
      const double de_err = ctrl.damping_estimate_N_s_m() / cp.damping_N_s_m - 1.0;
      std::printf(
          "[metrics] RLS %g Hz lambda %.4f: Ke_hat %.1f (%.2f %%), De_hat %.2f (%.2f %%), "
          "c_hat %.3f N\n",
          rate, lambda, ctrl.stiffness_estimate_N_m(), 100 * ke_err, ctrl.damping_estimate_N_s_m(),
          100 * de_err, ctrl.offset_estimate_N());
      // README ("Parts"): Ke and De within 0.3 % under the thesis's noise; with forgetting
      // (lambda 0.9995, a memory of 2000 samples) the damping estimate at 250 Hz is 0.9 % off.
      EXPECT_LT(std::abs(ke_err), 0.003);
      if (lambda == 1.0 || rate == 50.0)
        EXPECT_LT(std::abs(de_err), 0.003);
      else
        EXPECT_LT(std::abs(de_err), 0.01);
    }
  }
}

TEST(ImpedanceRls, CovarianceResetAndPolePlacement) {
  ImpedanceRlsParams p;
  p.omega_rad_s = 8.0;
  p.zeta = 1.0;
  p.initial_theta = {2000.0, 10.0, 0.0};
  ImpedanceRls ctrl(p);
  ctrl.update({1.0}, {2.0}, 0.01);
  EXPECT_GE(ctrl.state().rls_updates, 1);
  ctrl.reset_covariance();
  EXPECT_EQ(ctrl.state().covariance_resets, 1);
  EXPECT_DOUBLE_EQ(ctrl.state().covariance(0, 0), p.initial_covariance(0));
  // M = Ke/w^2, D = 2 zeta Ke/w - De on the current estimates.
  const ForceCommand c = ctrl.update({0.0}, {2.0}, 0.01);  // below the contact threshold: no RLS
  const double ke = ctrl.stiffness_estimate_N_m(), de = ctrl.damping_estimate_N_s_m();
  EXPECT_NEAR(ctrl.state().mass_kg, ke / 64.0, 1e-9);
  EXPECT_NEAR(ctrl.state().damping_N_s_m, 2.0 * ke / 8.0 - de, 1e-9);
  EXPECT_GT(c.velocity_m_s, 0.0);  // too little force: press further
}

}  // namespace
}  // namespace testbed::controllers::force
