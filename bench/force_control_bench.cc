// update() cost of the four force controllers (testbed_force_control) in a closed loop with a
// trivial spring plant (F = Ke x, x += u dt) at 250 Hz, so every controller sees realistic inputs.
// MPC is timed twice: bounds inactive (the QP ends at its warm start) and with tight input and
// rate bounds (gradient iterations + active-set polish). Ratios are against the PID.
// Build needs: benchmark::benchmark testbed_force_control.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench/ratio_reporter.h"
#include "controllers/force/impedance_rls.h"
#include "controllers/force/lqg.h"
#include "controllers/force/mpc.h"
#include "controllers/force/pid.h"

namespace {

using namespace testbed::controllers::force;

constexpr double kDt = 1.0 / 250.0;
constexpr double kKe = 1818.0;

template <class Controller>
void run_loop(benchmark::State& st, Controller& c) {
  double x = 0.0;
  long k = 0;
  for (auto _ : st) {
    const double ref = (k++ / 250) % 2 == 0 ? 5.0 : 2.0;  // 0.5 Hz square wave
    ForceMeasurement m;
    m.force_N = kKe * std::max(0.0, x);
    m.has_motion = true;
    m.position_m = x;
    const ForceCommand cmd = c.update(m, ForceReference{ref}, kDt);
    x += cmd.velocity_m_s * kDt;
    benchmark::DoNotOptimize(cmd);
  }
}

DiscreteModel model() { return make_contact_servo_model(kKe, 10.0, 0.02, 1, kDt); }

void BM_Pid(benchmark::State& st) {
  PidParams p;
  p.gains = {0.004, 0.002, 0.0, 0.0};
  Pid c(p);
  run_loop(st, c);
}
void BM_ImpedanceRls(benchmark::State& st) {
  ImpedanceRls c({});
  run_loop(st, c);
}
void BM_Lqg(benchmark::State& st) {
  LqgWeights w;
  w.integral_weight = 0.5;
  w.input_weight = 3e4;
  w.process_noise = 1e-4;
  Lqg c = design_lqg(model(), w);
  run_loop(st, c);
}
void BM_MpcBoundsInactive(benchmark::State& st) {
  MpcParams p;
  p.input_weight = 1e3;
  p.input_rate_weight = 3e4;
  p.process_noise = 1e-4;
  Mpc c(model(), p);
  run_loop(st, c);
}
void BM_MpcBoundsActive(benchmark::State& st) {
  MpcParams p;
  p.input_weight = 1.0;
  p.input_rate_weight = 1e2;
  p.process_noise = 1e-4;
  p.max_velocity_m_s = 0.004;
  p.min_velocity_m_s = -0.003;
  p.max_acceleration_m_s2 = 0.05;
  Mpc c(model(), p);
  run_loop(st, c);
}

BENCHMARK(BM_Pid)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ImpedanceRls)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Lqg)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcBoundsInactive)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcBoundsActive)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  testbed::bench::RatioReporter reporter({
      {"BM_ImpedanceRls", "BM_Pid", 1.0, "impedance+RLS vs PID"},
      {"BM_Lqg", "BM_Pid", 1.0, "LQG vs PID"},
      {"BM_MpcBoundsInactive", "BM_Pid", 1.0, "MPC (bounds inactive) vs PID"},
      {"BM_MpcBoundsActive", "BM_Pid", 1.0, "MPC (bounds active) vs PID"},
  });
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
