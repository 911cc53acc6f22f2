#include "tasks/force_controller_factory.h"

#include <fmt/format.h>

#include <stdexcept>

#include "controllers/force/lqg.h"
#include "controllers/force/pid.h"

namespace testbed::tasks {

namespace cf = controllers::force;

cf::DiscreteModel make_force_model(const scenario::ForceModelConfig& c, double dt_s) {
  if (c.type == "arx") {
    if (c.a.empty() || c.b.empty()) {
      throw std::invalid_argument("model type arx needs both a and b (a = [a1..an], b = [b1..bm])");
    }
    return cf::make_arx_model(c.a, c.b, dt_s);
  }
  return cf::make_contact_servo_model(c.stiffness_N_m, c.damping_N_s_m, c.servo_time_constant_s,
                                      c.delay_samples, dt_s);
}

namespace {

cf::PidParams pid_params(const scenario::ForceControllerConfig& c) {
  cf::PidParams p;
  const scenario::PidConfig& g = c.pid;
  p.gains = g.preset == "thesis_simulation"   ? cf::PidGains::thesis_simulation()
            : g.preset == "thesis_real_robot" ? cf::PidGains::thesis_real_robot()
                                              : cf::PidGains{g.p, g.i, g.d, g.n_rad_s};
  p.min_velocity_m_s = -c.max_velocity_m_s;
  p.max_velocity_m_s = c.max_velocity_m_s;
  p.anti_windup = g.anti_windup == "none"               ? cf::AntiWindup::kNone
                  : g.anti_windup == "back_calculation" ? cf::AntiWindup::kBackCalculation
                                                        : cf::AntiWindup::kClamping;
  p.filter = g.filter == "backward_euler" ? cf::FilterDiscretisation::kBackwardEuler
                                          : cf::FilterDiscretisation::kForwardEuler;
  return p;
}

}  // namespace

std::unique_ptr<cf::ForceController> make_force_controller(const scenario::ForceControllerConfig& c,
                                                           double dt_s) {
  if (c.type == "pid") {
    return std::make_unique<cf::ForceControllerAdapter<cf::Pid>>(cf::Pid(pid_params(c)), "pid");
  }
  if (c.type == "impedance_rls") {
    cf::ImpedanceRlsParams p;
    p.omega_rad_s = c.impedance.omega_rad_s;
    p.zeta = c.impedance.zeta;
    p.forgetting_factor = c.impedance.forgetting_factor;
    p.initial_theta = {c.impedance.initial_stiffness_N_m, c.impedance.initial_damping_N_s_m, 0.0};
    p.min_contact_force_N = c.impedance.min_contact_force_N;
    p.min_velocity_m_s = -c.max_velocity_m_s;
    p.max_velocity_m_s = c.max_velocity_m_s;
    return std::make_unique<cf::ForceControllerAdapter<cf::ImpedanceRls>>(cf::ImpedanceRls(p),
                                                                          "impedance_rls");
  }
  if (c.type == "lqg") {
    const cf::DiscreteModel model = make_force_model(c.lqg.model, dt_s);
    cf::LqgWeights w;
    w.output_weight = c.lqg.output_weight;
    w.integral_weight = c.lqg.integral_weight;
    w.input_weight = c.lqg.input_weight;
    w.process_noise = c.lqg.process_noise;
    w.measurement_noise_N2 = c.lqg.measurement_noise_N2;
    return std::make_unique<cf::ForceControllerAdapter<cf::Lqg>>(
        cf::design_lqg(model, w, {-c.max_velocity_m_s, c.max_velocity_m_s}), "lqg");
  }
  if (c.type == "mpc") {
    const cf::DiscreteModel model = make_force_model(c.mpc.model, dt_s);
    cf::MpcParams p;
    p.prediction_horizon = c.mpc.prediction_horizon;
    p.control_horizon = c.mpc.control_horizon;
    p.output_weight = c.mpc.output_weight;
    p.input_weight = c.mpc.input_weight;
    p.input_rate_weight = c.mpc.input_rate_weight;
    p.max_acceleration_m_s2 = c.mpc.max_acceleration_m_s2;
    p.measurement_noise_N2 = c.mpc.measurement_noise_N2;
    p.min_velocity_m_s = -c.max_velocity_m_s;
    p.max_velocity_m_s = c.max_velocity_m_s;
    return std::make_unique<cf::ForceControllerAdapter<cf::Mpc>>(cf::Mpc(model, p), "mpc");
  }
  throw std::invalid_argument(fmt::format("force_controller.type '{}' is not available", c.type));
}

}  // namespace testbed::tasks
