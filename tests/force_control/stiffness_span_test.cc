// The same gains on surfaces from 500 to 5000 N/m (10x), at 50 and 250 Hz: which controllers
// stay stable and settle. Gains are the SI ones of the other tests (designed for 1818 N/m).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "controllers/force/impedance_rls.h"
#include "controllers/force/lqg.h"
#include "controllers/force/mpc.h"
#include "controllers/force/pid.h"
#include "tests/force_control/force_sim.h"

namespace testbed::controllers::force {
namespace {

using test::ContactPlant;
using test::ContactPlantParams;

double step5(double) { return 5.0; }

struct Outcome {
  bool settled;
  analysis::StepMetrics m;
};

template <class Controller>
Outcome run(Controller& c, double ke, double rate) {
  ContactPlantParams cp;
  cp.stiffness_N_m = ke;
  ContactPlant plant(cp, 1.0 / rate);
  const test::Trace tr = test::simulate(c, plant, step5, 6.0, 1.0 / rate);
  if (tr.t_s.size() < 10) return {false, {}};
  const analysis::StepMetrics m = test::step_metrics(tr, 0.0, 5.0);
  return {test::settled(m, 5.0), m};
}

DiscreteModel nominal_model(double rate) {
  return make_contact_servo_model(test::kSeriesStiffness_N_m, 10.0, 0.02, 1, 1.0 / rate);
}

// What each controller does on each surface: settled within 5 s (2 %), rise 10-90 (s), overshoot
// (%, to 0.1 as printed), settling 2 % (s). Deterministic (no noise): held to the printed digit,
// the settling to the sample.
struct Expected {
  bool settled;
  double rise_s, overshoot_percent, settling_2_s;
};
struct SpanRow {
  double rate_hz, ke_N_m;
  Expected by_controller[4];  // PID, impedance + RLS, LQG, MPC
};
const SpanRow kSpan[] = {
    {50,
     500,
     {{false, 0.685, 14.2, 5.320},
      {true, 0.375, 0.2, 0.740},
      {true, 0.590, 15.5, 4.340},
      {true, 0.507, 7.2, 4.060}}},
    {50,
     1000,
     {{true, 0.355, 9.0, 3.940},
      {true, 0.370, 0.3, 0.660},
      {true, 0.316, 10.1, 3.300},
      {true, 0.242, 2.8, 1.540}}},
    {50,
     1818,
     {{true, 0.171, 6.0, 2.680},
      {true, 0.350, 0.4, 0.580},
      {true, 0.163, 6.8, 2.380},
      {true, 0.104, 3.7, 0.300}}},
    {50,
     3000,
     {{true, 0.087, 11.7, 1.620},
      {true, 0.321, 0.5, 0.520},
      {true, 0.082, 5.6, 1.640},
      {true, 0.061, 24.1, 0.560}}},
    {50,
     5000,
     {{true, 0.053, 37.4, 0.720},
      {true, 0.258, 0.7, 0.440},
      {true, 0.045, 25.6, 0.940},
      {true, 0.043, 61.3, 1.660}}},
    {250,
     500,
     {{false, 0.721, 13.7, 5.376},
      {true, 0.366, 0.1, 0.708},
      {true, 0.546, 13.6, 4.092},
      {true, 0.233, 12.5, 1.336}}},
    {250,
     1000,
     {{true, 0.398, 8.5, 3.968},
      {true, 0.361, 0.2, 0.644},
      {true, 0.302, 8.6, 3.028},
      {true, 0.131, 5.4, 0.804}}},
    {250,
     1818,
     {{true, 0.220, 5.5, 2.704},
      {true, 0.347, 0.2, 0.588},
      {true, 0.169, 5.6, 2.092},
      {true, 0.071, 1.9, 0.124}}},
    {250,
     3000,
     {{true, 0.124, 3.7, 1.640},
      {true, 0.324, 0.2, 0.536},
      {true, 0.097, 3.9, 1.324},
      {true, 0.046, 24.7, 0.360}}},
    {250,
     5000,
     {{true, 0.068, 6.2, 0.564},
      {true, 0.285, 0.3, 0.472},
      {true, 0.052, 4.1, 0.572},
      {true, 0.034, 68.2, 1.304}}},
};

TEST(StiffnessSpan, SameGainsFrom500To5000NPerM) {
  int unstable_adaptive = 0;
  for (const SpanRow& row : kSpan) {
    const double rate = row.rate_hz, ke = row.ke_N_m;
    {
      PidParams pp;
      pp.gains = {0.004, 0.002, 0.0, 0.0};
      Pid pid(pp);
      ImpedanceRls imp({});
      LqgWeights lw;
      lw.integral_weight = 0.5;
      lw.input_weight = 3e4;
      lw.process_noise = 1e-4;
      Lqg lqg = design_lqg(nominal_model(rate), lw);
      MpcParams mp;
      mp.input_weight = 1e3;
      mp.input_rate_weight = 3e4;
      mp.process_noise = 1e-4;
      Mpc mpc(nominal_model(rate), mp);
      const Outcome o[4] = {run(pid, ke, rate), run(imp, ke, rate), run(lqg, ke, rate),
                            run(mpc, ke, rate)};
      const char* names[4] = {"PID", "Impedance+RLS", "LQG", "MPC"};
      for (int i = 0; i < 4; ++i) {
        std::printf("[span] %3g Hz Ke %5g  %-14s %s  rise %.3f s  OS %5.1f %%  ts2 %.3f s\n", rate,
                    ke, names[i], o[i].settled ? "settled    " : "NOT SETTLED",
                    o[i].m.rise_time_10_90_s, o[i].m.overshoot_percent, o[i].m.settling_time_2_s);
      }
      if (!o[1].settled) ++unstable_adaptive;
      for (int i = 0; i < 4; ++i) {
        const Expected& e = row.by_controller[i];
        const std::string what = std::string(names[i]) + " " + std::to_string(int(rate)) +
                                 " Hz Ke " + std::to_string(int(ke));
        EXPECT_EQ(o[i].settled, e.settled) << what;
        EXPECT_NEAR(o[i].m.rise_time_10_90_s, e.rise_s, 1e-3) << what;
        EXPECT_NEAR(o[i].m.overshoot_percent, e.overshoot_percent, 0.05 + 1e-9) << what;
        EXPECT_NEAR(o[i].m.settling_time_2_s, e.settling_2_s, 0.5 / rate) << what;
      }
    }
  }
  EXPECT_EQ(unstable_adaptive, 0);
  // The claim, from the table rather than the rows: pole placement on the RLS estimates keeps
  // the impedance controller's response over the 10x span (overshoot under 1 %, settling
  // within 0.44-0.74 s), while the fixed gains' loop gain scales with Ke: at 50 Hz each
  // fixed-gain controller overshoots at 5000 N/m by more than 3x what it does at 1818 N/m.
  for (const SpanRow& row : kSpan) {
    EXPECT_LT(row.by_controller[1].overshoot_percent, 1.0);
    EXPECT_LT(row.by_controller[1].settling_2_s, 0.75);
  }
  for (int i : {0, 2, 3}) {
    EXPECT_GT(kSpan[4].by_controller[i].overshoot_percent,
              3.0 * kSpan[2].by_controller[i].overshoot_percent)
        << i;
  }
}

}  // namespace
}  // namespace testbed::controllers::force
