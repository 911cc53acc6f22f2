#include "controllers/force/pid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/force_control/force_sim.h"

namespace testbed::controllers::force {
namespace {

using test::ArxPlant;
using test::ContactPlant;
using test::ContactPlantParams;

double step5(double) { return 5.0; }

// SI gains for the 1818 N/m probe-on-plate contact, servo 20 ms, one-sample delay.
PidParams si_params() {
  PidParams p;
  p.gains = {0.004, 0.002, 0.0, 0.0};
  p.min_velocity_m_s = -0.05;
  p.max_velocity_m_s = 0.05;
  return p;
}

TEST(Pid, DerivativeFilterIsForwardEulerWithPoleOneMinusNdt) {
  PidParams p;
  p.gains = {0.0, 0.0, 0.05, 106.0};
  p.min_velocity_m_s = -1e9;
  p.max_velocity_m_s = 1e9;
  Pid pid(p);
  const double dt = 1.0 / 250.0;  // N dt = 0.424 < 1: no clamp
  pid.update({0.0}, {0.0}, dt);   // e = 0 initialises the filter
  // Unit step in e: d_k = D N (1 - N dt)^k.
  for (int k = 0; k < 5; ++k) {
    const ForceCommand c = pid.update({0.0}, {1.0}, dt);
    EXPECT_NEAR(c.velocity_m_s, 0.05 * 106.0 * std::pow(1.0 - 106.0 * dt, k), 1e-12);
    EXPECT_FALSE(pid.state().derivative_filter_clamped);
  }
}

TEST(Pid, ThesisNAt50HzIsClampedToTheDeadbeatFilter) {
  for (double n : {106.0, 1e6}) {
    PidParams p;
    p.gains = {0.0, 0.0, 0.05, n};
    p.min_velocity_m_s = -1e9;
    p.max_velocity_m_s = 1e9;
    Pid pid(p);
    const double dt = 0.02;  // N dt = 2.12 (or 2e4) > 2: forward Euler would diverge
    pid.update({0.0}, {0.0}, dt);
    const ForceCommand c1 = pid.update({0.0}, {1.0}, dt);
    const ForceCommand c2 = pid.update({0.0}, {1.0}, dt);
    EXPECT_TRUE(pid.state().derivative_filter_clamped);
    EXPECT_DOUBLE_EQ(pid.state().effective_n_rad_s, 50.0);
    EXPECT_NEAR(c1.velocity_m_s, 0.05 / dt, 1e-12);  // D (e_k - e_{k-1}) / dt
    EXPECT_NEAR(c2.velocity_m_s, 0.0, 1e-12);
  }
}

TEST(Pid, ThesisSimulationGainsOnThesisArxModel) {
  // Table 3.1 (simulation on the identified model, 50 Hz): rise 0.07 s, OS < 2 %, ts2 0.15 s.
  // The printed gains do not give that on the printed model (README, "As the thesis
  // simulated"): noise-free here, rise 0.123 s and ts2 0.26 s with the filter clamped to
  // 1/dt; the cell's linear-model run with the thesis's noise gives 0.133 s / 0.22 s
  // (ForceStudy pins those). Held at what they are, and apart from the thesis's.
  struct Variant {
    const char* name;
    FilterDiscretisation filter;
    double n;
    test::PublishedStep want;
  };
  for (const Variant& v :
       {Variant{"forward Euler, N 106 -> 1/dt",
                FilterDiscretisation::kForwardEuler,
                106.0,
                {0.123, 1.17, 0.26}},
        Variant{"backward Euler, N 106",
                FilterDiscretisation::kBackwardEuler,
                106.0,
                {0.109, 1.16, 0.30}},
        Variant{"no D term", FilterDiscretisation::kForwardEuler, 0.0, {0.077, 37.56, 0.70}}}) {
    PidParams p;
    p.gains = PidGains::thesis_simulation();
    p.gains.n_rad_s = v.n;
    p.filter = v.filter;
    p.min_velocity_m_s = -1e3;  // the model's input unit is not SI: no limits
    p.max_velocity_m_s = 1e3;
    Pid pid(p);
    ArxPlant plant;
    const test::Trace tr = test::simulate(pid, plant, step5, 3.0, 0.02);
    const analysis::StepMetrics m = test::step_metrics(tr, 0.0, 5.0);
    test::print_metrics(std::string("PID thesis sim gains, ARX eq4.1, ") + v.name, m);
    EXPECT_TRUE(test::settled(m, 1.0)) << v.name;
    test::expect_step_metrics(m, v.want, 0.02, v.name);
    // The thesis's 0.15 s is missed by at least two samples (0.26 s or more), with or without
    // the D term: what the README reports as "not met".
    EXPECT_GE(m.settling_time_2_s, 0.15 + 2 * 0.02) << v.name;
  }
}

TEST(Pid, ThesisSimulationGainsOnK150D5PlantDoNotSettle) {
  // The impedance simulation plant of sec. 3.3.1 (K = 150 N/m, D = 5 N s/m) in SI units with an
  // ideal servo: the damper feeds u straight into F (gain P De = 5 > 1 per sample round trip),
  // so P = 1 (m/s)/N cannot be stable there; record what happens.
  for (double rate : {50.0, 250.0}) {
    for (int delay : {0, 1}) {
      PidParams p;
      p.gains = PidGains::thesis_simulation();
      p.min_velocity_m_s = -1e3;
      p.max_velocity_m_s = 1e3;
      Pid pid(p);
      ContactPlantParams cp;
      cp.stiffness_N_m = 150.0;
      cp.damping_N_s_m = 5.0;
      cp.servo_time_constant_s = 0.0;
      cp.delay_samples = delay;
      ContactPlant plant(cp, 1.0 / rate);
      const test::Trace tr = test::simulate(pid, plant, step5, 2.0, 1.0 / rate);
      std::printf("[metrics] PID thesis sim gains on K150 D5, %g Hz, delay %d: max |F| %.3g N\n",
                  rate, delay, tr.max_abs_force_N());
      const analysis::StepMetrics m = test::step_metrics(tr, 0.0, 5.0);
      EXPECT_FALSE(test::settled(m, 2.0));
      EXPECT_GT(tr.max_abs_force_N(), 30.0);
    }
  }
}

TEST(Pid, SiGainsStepOnSeriesContact) {
  // The slow SI gains (I 0.002) on the test plant: the integrator's pole sets a 2.7 s tail.
  const test::PublishedStep want[2] = {{0.171, 6.05, 2.680}, {0.220, 5.46, 2.704}};
  int i = 0;
  for (double rate : {50.0, 250.0}) {
    Pid pid(si_params());
    ContactPlant plant({}, 1.0 / rate);
    const test::Trace tr = test::simulate(pid, plant, step5, 5.0, 1.0 / rate);
    const analysis::StepMetrics m = test::step_metrics(tr, 0.0, 5.0);
    test::print_metrics("PID SI gains, Ke 1818, " + std::to_string(int(rate)) + " Hz", m);
    EXPECT_TRUE(test::settled(m, 3.0));
    test::expect_step_metrics(m, want[i++], 1.0 / rate, std::to_string(int(rate)) + " Hz");
  }
}

TEST(Pid, AntiWindupRecoversWithoutBigOvershoot) {
  const double rate = 250.0;
  double overshoot[3];
  int i = 0;
  for (AntiWindup aw : {AntiWindup::kNone, AntiWindup::kClamping, AntiWindup::kBackCalculation}) {
    PidParams p = si_params();
    p.gains.i = 0.04;
    p.max_velocity_m_s = 0.002;  // saturates for most of the 0 -> 5 N approach
    p.min_velocity_m_s = -0.002;
    p.anti_windup = aw;
    Pid pid(p);
    ContactPlant plant({}, 1.0 / rate);
    const test::Trace tr = test::simulate(pid, plant, step5, 6.0, 1.0 / rate);
    const analysis::StepMetrics m = test::step_metrics(tr, 0.0, 5.0);
    test::print_metrics("PID anti-windup " + std::to_string(i) + " (0 none,1 clamp,2 backcalc)", m);
    overshoot[i++] = m.overshoot_percent;
  }
  // Without anti-windup the integrator winds up over the 1.1 s saturated approach and the force
  // overshoots by 95 %; clamping and back-calculation cut it to under 6 %.
  EXPECT_NEAR(overshoot[0], 95.09, 0.05);
  EXPECT_NEAR(overshoot[1], 3.82, 0.05);
  EXPECT_NEAR(overshoot[2], 5.83, 0.05);
}

TEST(Pid, InvalidInputHoldsTheCommand) {
  Pid pid(si_params());
  const ForceCommand c1 = pid.update({1.0}, {5.0}, 0.02);
  const ForceCommand c2 = pid.update({std::nan("")}, {5.0}, 0.02);
  EXPECT_EQ(c2.status, ControlStatus::kInvalidInput);
  EXPECT_DOUBLE_EQ(c2.velocity_m_s, c1.velocity_m_s);
  EXPECT_EQ(pid.update({1.0}, {5.0}, 0.0).status, ControlStatus::kInvalidInput);
}

}  // namespace
}  // namespace testbed::controllers::force
