#include "controllers/force/pid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace testbed::controllers::force {

Pid::Pid(PidParams params) : params_(params) {
  const PidGains& g = params_.gains;
  if (!std::isfinite(g.p) || !std::isfinite(g.i) || !std::isfinite(g.d) || !(g.n_rad_s >= 0)) {
    throw std::invalid_argument("Pid: gains must be finite and N >= 0");
  }
  if (!(params_.min_velocity_m_s <= 0.0 && params_.max_velocity_m_s >= 0.0)) {
    throw std::invalid_argument("Pid: need min_velocity_m_s <= 0 <= max_velocity_m_s");
  }
  if (params_.anti_windup == AntiWindup::kBackCalculation &&
      !(params_.back_calculation_time_s > 0)) {
    throw std::invalid_argument("Pid: back_calculation_time_s must be > 0");
  }
}

ForceCommand Pid::update(const ForceMeasurement& measurement, const ForceReference& reference,
                         double dt_s) {
  if (!std::isfinite(measurement.force_N) || !std::isfinite(reference.force_N) || !(dt_s > 0) ||
      !std::isfinite(dt_s)) {
    return {state_.velocity_m_s, state_.position_m, ControlStatus::kInvalidInput};
  }
  const PidGains& g = params_.gains;
  PidState& s = state_;
  const double e = reference.force_N - measurement.force_N;
  if (!s.initialised) {
    s.filter_N = e;
    s.initialised = true;
  }

  double n = g.n_rad_s;
  s.derivative_filter_clamped = false;
  if (params_.filter == FilterDiscretisation::kForwardEuler && n * dt_s > 1.0) {
    n = 1.0 / dt_s;
    s.derivative_filter_clamped = true;
  }
  s.effective_n_rad_s = n;

  // Derivative term and filter state update.
  double d_term = 0.0;
  if (g.d != 0.0 && n > 0.0) {
    if (params_.filter == FilterDiscretisation::kForwardEuler) {
      d_term = g.d * n * (e - s.filter_N);
      s.filter_N += n * dt_s * (e - s.filter_N);
    } else {
      s.filter_N = (s.filter_N + n * dt_s * e) / (1.0 + n * dt_s);
      d_term = g.d * n * (e - s.filter_N);
    }
  }

  const double p_term = g.p * e;
  const double i_term = g.i * s.integral_N_s;
  const double v = p_term + i_term + d_term;
  const double u = std::clamp(v, params_.min_velocity_m_s, params_.max_velocity_m_s);
  s.saturated = (u != v);

  switch (params_.anti_windup) {
    case AntiWindup::kNone:
      s.integral_N_s += dt_s * e;
      break;
    case AntiWindup::kClamping: {
      // Integrate unless saturated and the integral's contribution would push further out.
      const bool pushes_out = (v > u && g.i * e > 0.0) || (v < u && g.i * e < 0.0);
      if (!pushes_out) s.integral_N_s += dt_s * e;
      break;
    }
    case AntiWindup::kBackCalculation:
      if (g.i != 0.0) {
        s.integral_N_s += dt_s * (e + (u - v) / (g.i * params_.back_calculation_time_s));
      }
      break;
  }

  s.error_N = e;
  s.p_term_m_s = p_term;
  s.i_term_m_s = i_term;
  s.d_term_m_s = d_term;
  s.velocity_m_s = u;
  s.position_m += dt_s * u;  // forward Euler: x_{k+1} = x_k + dt u_k (the end of this period)
  return {u, s.position_m, s.saturated ? ControlStatus::kSaturated : ControlStatus::kOk};
}

}  // namespace testbed::controllers::force
