#pragma once
// A small force-control run folder (IRB120 probe on a plate) with an analytic first-order
// step response, F_true = F_ref (1 - exp(-(t - t0) / tau)), so its step metrics are known in
// closed form: rise 10-90 = tau ln 9, rise 5-95 = tau ln 19, settling 5 % = tau ln 20,
// settling 2 % = tau ln 50, no overshoot.
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "tests/report/synthetic_run.h"

namespace testbed::report::testing {

struct SyntheticForceRunOptions {
  std::string scenario = "irb120_force_step";
  std::string controller = "pid";
  double tau_s = 0.05;
  double force_ref_N = 5.0;
  double true_stiffness_N_m = 1818.2;
  double true_damping_N_s_m = 12.5;
  bool with_rls = false;          // impedance_rls: RLS columns and metrics section
  bool settled_2_percent = true;  // false: settling_time_2_s is null (never reached)
  double solve_mean_us = 3.5;
  double solve_max_us = 41.0;
};

// Phases on the log's time axis [s]: move_home 0-0.2, tare 0.2-0.4, approach 0.4-1.0,
// force_control 1.0-3.0 (t_control_start_s = 1.0), retract 3.0-3.2; 200 Hz rows.
inline constexpr double kSyntheticApproachStart_s = 0.4;
inline constexpr double kSyntheticControlStart_s = 1.0;

inline double synthetic_step_force_N(const SyntheticForceRunOptions& o, double t_s) {
  const double since = t_s - kSyntheticControlStart_s;
  return since < 0 ? 0.0 : o.force_ref_N * (1.0 - std::exp(-since / o.tau_s));
}

inline void write_synthetic_force_run(const std::filesystem::path& dir,
                                      const SyntheticForceRunOptions& o = {}) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto num = [](double v) { return std::isnan(v) ? std::string("nan") : fmt::format("{:.9g}", v); };
  std::string log =
      "t_s,phase,force_ref_N,force_measured_N,force_true_N,velocity_cmd_m_s,position_cmd_m,"
      "rls_stiffness_N_m,rls_damping_N_s_m,rls_offset_N,controller_solve_us,plate_force_N,"
      "wrist_force_z_N,q_1_rad\n";
  for (int i = 0; i <= 640; ++i) {
    const double t = i * 0.005;
    const int phase = t < 0.2 ? 0 : t < 0.4 ? 1 : t < 1.0 ? 2 : t < 3.0 ? 3 : 4;
    const bool control = phase == 3;
    const double since = t - kSyntheticControlStart_s;
    const double f = phase == 4 ? 0.0 : synthetic_step_force_N(o, t);
    const double velocity = control ? (o.force_ref_N - f) * 0.002 : phase == 2 ? 0.01 : 0.0;
    const double k =
        control && o.with_rls ? o.true_stiffness_N_m * (1.0 - 0.5 * std::exp(-since / 0.3)) : nan;
    const double d =
        control && o.with_rls ? o.true_damping_N_s_m * (1.0 + 0.8 * std::exp(-since / 0.4)) : nan;
    log += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", num(t), phase,
                       num(control ? o.force_ref_N : nan), num(f + 0.05 * std::sin(37.0 * t)),
                       num(f), num(velocity), num(0.3 - 0.001 * t), num(k), num(d),
                       num(o.with_rls && control ? 0.01 : nan), num(control ? 4.0 : nan), num(f),
                       num(-f), num(0.1 * t));
  }
  write_file(dir / "log.csv", log);

  const double tau = o.tau_s;
  const double end_error = o.force_ref_N * std::exp(-2.0 / tau);
  std::string rls;
  if (o.with_rls) {
    rls = fmt::format(
        R"(, "rls": {{"stiffness_estimate_N_m": {}, "stiffness_error_percent": {},
     "damping_estimate_N_s_m": {}, "damping_error_percent": {}}})",
        num(o.true_stiffness_N_m * 0.99), num(-1.0), num(o.true_damping_N_s_m * 1.05), num(5.0));
  }
  write_file(
      dir / "metrics.json",
      fmt::format(R"({{
  "scenario": "{}",
  "outcome": {{"status": "completed", "message": "completed"}},
  "force_control": {{
    "controller": "{}", "rate_hz": 50, "reference": "step", "t_control_start_s": {},
    "true_stiffness_N_m": {}, "true_damping_N_s_m": {},
    "step": {{"rise_time_10_90_s": {}, "rise_time_5_95_s": {}, "overshoot_percent": 0,
             "settling_time_5_s": {}, "settling_time_2_s": {}, "steady_state_error_N": {},
             "peak_force_N": {}}},
    "solve_time_us": {{"mean": {}, "max": {}}}{}
  }}
}}
)",
                  o.scenario, o.controller, num(kSyntheticControlStart_s),
                  num(o.true_stiffness_N_m), num(o.true_damping_N_s_m), num(tau * std::log(9.0)),
                  num(tau * std::log(19.0)), num(tau * std::log(20.0)),
                  o.settled_2_percent ? num(tau * std::log(50.0)) : "null", num(end_error),
                  num(o.force_ref_N - end_error), num(o.solve_mean_us), num(o.solve_max_us), rls));
}

}  // namespace testbed::report::testing
