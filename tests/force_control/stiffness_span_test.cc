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

TEST(StiffnessSpan, SameGainsFrom500To5000NPerM) {
  int unstable_adaptive = 0;
  for (double rate : {50.0, 250.0}) {
    for (double ke : {500.0, 1000.0, 1818.0, 3000.0, 5000.0}) {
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
    }
  }
  EXPECT_EQ(unstable_adaptive, 0);
}

}  // namespace
}  // namespace testbed::controllers::force
