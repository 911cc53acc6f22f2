#pragma once
// The force controllers' section of a scenario (force_controller:), beside the controllers.
// Header-only, the schema's way (scenario/scenario.h aggregates it); it includes nothing but the
// schema's checks.
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/checks.h"

namespace testbed::controllers::force {

// Force controllers (seed 2, chapter 3): gains in SI units of the loop force (N) -> velocity
// along the tool axis (m/s).
struct PidConfig {
  // custom: the gains below. thesis_simulation: P 1, I 0.1, D 0.05, N 106; thesis_real_robot:
  // P 0.4, I 0.15, D 1, N 1 (thesis 3.1.3, in the units of its identified model).
  std::string preset = "custom";
  double p = 0.004;                      // (m/s)/N
  double i = 0.0;                        // (m/s)/(N s)
  double d = 0.0;                        // m/N
  double n_rad_s = 0.0;                  // derivative filter pole; 0: no D term
  std::string anti_windup = "clamping";  // none | clamping | back_calculation
  std::string filter = "forward_euler";  // forward_euler | backward_euler
  template <class V>
  void visit(V& v) {
    v.field("preset", preset,
            scenario::checks::one_of({"custom", "thesis_simulation", "thesis_real_robot"}));
    v.field("p", p, scenario::checks::in_range(0.0, 1e3));
    v.field("i", i, scenario::checks::in_range(0.0, 1e3));
    v.field("d", d, scenario::checks::in_range(0.0, 1e3));
    v.field("n_rad_s", n_rad_s, scenario::checks::in_range(0.0, 1e7));
    v.field("anti_windup", anti_windup,
            scenario::checks::one_of({"none", "clamping", "back_calculation"}));
    v.field("filter", filter, scenario::checks::one_of({"forward_euler", "backward_euler"}));
  }
};

struct ImpedanceConfig {
  double omega_rad_s = 10.0;  // closed-loop poles at -omega (zeta 1); thesis: 5
  double zeta = 1.0;
  double forgetting_factor = 0.999;
  double initial_stiffness_N_m = 5000.0;  // RLS start (an overestimate only slows the start)
  double initial_damping_N_s_m = 10.0;
  double min_contact_force_N = 0.2;  // RLS runs above this force
  template <class V>
  void visit(V& v) {
    v.field("omega_rad_s", omega_rad_s, scenario::checks::in_range(1e-3, 1e4));
    v.field("zeta", zeta, scenario::checks::in_range(0.1, 10.0));
    v.field("forgetting_factor", forgetting_factor, scenario::checks::in_range(0.5, 1.0));
    v.field("initial_stiffness_N_m", initial_stiffness_N_m, scenario::checks::in_range(1.0, 1e7));
    v.field("initial_damping_N_s_m", initial_damping_N_s_m, scenario::checks::in_range(0.0, 1e5));
    v.field("min_contact_force_N", min_contact_force_N, scenario::checks::non_negative());
  }
};

// A linear model of the loop, velocity reference (m/s) -> force (N): what LQG and MPC are
// designed on (each its own: they need different servo lags and delays to do their best), and
// the plant of `task.force.plant: linear_model`.
struct ForceModelConfig {
  // contact_servo: first-order velocity servo on a spring-damper contact, with input delay.
  // arx: A(q) y = B(q) u, a = [a1..an], b = [b1..bm] (b0 = 0), at the control rate.
  std::string type = "contact_servo";  // contact_servo | arx
  double stiffness_N_m = 1818.0;       // probe 2000 in series with plate 20000
  double damping_N_s_m = 4.5;
  double servo_time_constant_s = 0.0;
  int delay_samples = 1;
  std::vector<double> a;
  std::vector<double> b;
  template <class V>
  void visit(V& v) {
    v.field("type", type, scenario::checks::one_of({"contact_servo", "arx"}));
    v.field("stiffness_N_m", stiffness_N_m, scenario::checks::in_range(1e-3, 1e8));
    v.field("damping_N_s_m", damping_N_s_m, scenario::checks::in_range(0.0, 1e6));
    v.field("servo_time_constant_s", servo_time_constant_s, scenario::checks::in_range(0.0, 10.0));
    v.field("delay_samples", delay_samples, scenario::checks::at_least(0));
    v.field("a", a);
    v.field("b", b);
  }
};

struct LqgConfig {
  ForceModelConfig model;         // the design model
  double output_weight = 1.0;     // 1/N^2
  double integral_weight = 10.0;  // 1/(N s)^2
  double input_weight = 1e4;      // (s/m)^2
  double process_noise = 1e-6;    // (m/s)^2 through B
  double measurement_noise_N2 = 0.01;
  template <class V>
  void visit(V& v) {
    v.field("model", model);
    v.field("output_weight", output_weight, scenario::checks::in_range(0.0, 1e9));
    v.field("integral_weight", integral_weight, scenario::checks::in_range(0.0, 1e9));
    v.field("input_weight", input_weight, scenario::checks::in_range(1e-12, 1e12));
    v.field("process_noise", process_noise, scenario::checks::in_range(0.0, 1e3));
    v.field("measurement_noise_N2", measurement_noise_N2, scenario::checks::in_range(1e-12, 1e3));
  }
};

struct MpcConfig {
  ForceModelConfig model;       // the prediction model
  int prediction_horizon = 20;  // thesis: 20
  int control_horizon = 10;     // thesis: 10
  double output_weight = 1.0;
  double input_weight = 1.0;
  double input_rate_weight = 1e4;
  double max_acceleration_m_s2 = 1.0;
  double measurement_noise_N2 = 0.01;
  template <class V>
  void visit(V& v) {
    v.field("model", model);
    v.field("prediction_horizon", prediction_horizon, scenario::checks::at_least(1));
    v.field("control_horizon", control_horizon, scenario::checks::at_least(1));
    v.field("output_weight", output_weight, scenario::checks::in_range(0.0, 1e9));
    v.field("input_weight", input_weight, scenario::checks::in_range(0.0, 1e12));
    v.field("input_rate_weight", input_rate_weight, scenario::checks::in_range(0.0, 1e12));
    v.field("max_acceleration_m_s2", max_acceleration_m_s2, scenario::checks::in_range(1e-6, 1e3));
    v.field("measurement_noise_N2", measurement_noise_N2, scenario::checks::in_range(1e-12, 1e3));
  }
};

struct ForceControllerConfig {
  std::string type = "pid";        // pid | impedance_rls | lqg | mpc
  double max_velocity_m_s = 0.05;  // output limit along the tool axis (both directions)
  PidConfig pid;
  ImpedanceConfig impedance;
  LqgConfig lqg;
  MpcConfig mpc;

  ForceModelConfig plant;  // plant of task.force.plant: linear_model
  template <class V>
  void visit(V& v) {
    v.field("type", type, scenario::checks::one_of({"pid", "impedance_rls", "lqg", "mpc"}));
    // Up to 100: a linear_model plant's input is in its identification's units (the thesis's
    // model is not in m/s); on the cell the joint speed limits bound the motion anyway.
    v.field("max_velocity_m_s", max_velocity_m_s, scenario::checks::in_range(1e-5, 100.0));
    v.field("pid", pid);
    v.field("impedance", impedance);
    v.field("lqg", lqg);
    v.field("mpc", mpc);
    v.field("plant", plant);
  }
};

}  // namespace testbed::controllers::force
