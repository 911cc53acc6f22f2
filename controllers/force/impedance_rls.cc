#include "controllers/force/impedance_rls.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace testbed::controllers::force {

ImpedanceRls::ImpedanceRls(ImpedanceRlsParams params) : params_(std::move(params)) {
  const ImpedanceRlsParams& p = params_;
  if (!(p.omega_rad_s > 0) || !(p.zeta > 0)) {
    throw std::invalid_argument("ImpedanceRls: omega and zeta must be > 0");
  }
  if (!(p.forgetting_factor > 0 && p.forgetting_factor <= 1)) {
    throw std::invalid_argument("ImpedanceRls: forgetting factor must be in (0, 1]");
  }
  if (!(p.initial_covariance.array() > 0).all() || !(p.max_covariance_trace > 0)) {
    throw std::invalid_argument("ImpedanceRls: covariances must be > 0");
  }
  if (!(p.min_stiffness_N_m > 0 && p.max_stiffness_N_m >= p.min_stiffness_N_m)) {
    throw std::invalid_argument("ImpedanceRls: need 0 < min_stiffness <= max_stiffness");
  }
  if (!(p.min_velocity_m_s <= 0.0 && p.max_velocity_m_s >= 0.0)) {
    throw std::invalid_argument("ImpedanceRls: need min_velocity_m_s <= 0 <= max_velocity_m_s");
  }
  reset();
}

void ImpedanceRls::reset() {
  state_.reset();
  state_.theta = params_.initial_theta;
  state_.covariance = params_.initial_covariance.asDiagonal();
}

void ImpedanceRls::reset_covariance() {
  state_.covariance = params_.initial_covariance.asDiagonal();
  ++state_.covariance_resets;
}

ForceCommand ImpedanceRls::update(const ForceMeasurement& measurement,
                                  const ForceReference& reference, double dt_s) {
  ImpedanceRlsState& s = state_;
  const bool finite_motion = !measurement.has_motion || (std::isfinite(measurement.position_m) &&
                                                         std::isfinite(measurement.velocity_m_s));
  if (!std::isfinite(measurement.force_N) || !std::isfinite(reference.force_N) || !finite_motion ||
      !(dt_s > 0) || !std::isfinite(dt_s)) {
    return {s.velocity_m_s, s.position_m, ControlStatus::kInvalidInput};
  }
  const double F = measurement.force_N;

  // RLS on the contact model (eq. 3.1 with forgetting).
  if (F > params_.min_contact_force_N) {
    const Eigen::Vector3d phi(measurement.has_motion ? measurement.position_m : s.position_m,
                              measurement.has_motion ? measurement.velocity_m_s : s.velocity_m_s,
                              1.0);
    const double lambda = params_.forgetting_factor;
    const Eigen::Vector3d Pphi = s.covariance * phi;
    const double denom = lambda + phi.dot(Pphi);
    const Eigen::Vector3d gain = Pphi / denom;
    s.prediction_error_N = F - phi.dot(s.theta);
    s.theta += gain * s.prediction_error_N;
    s.covariance = (s.covariance - gain * Pphi.transpose()) / lambda;
    s.covariance = 0.5 * (s.covariance + s.covariance.transpose()).eval();
    ++s.rls_updates;
    if (!(s.covariance.trace() <= params_.max_covariance_trace)) reset_covariance();
  }

  // Pole placement (eq. 3.6) on the clamped estimates.
  const double w = params_.omega_rad_s;
  const double ke = std::clamp(s.theta(0), params_.min_stiffness_N_m, params_.max_stiffness_N_m);
  const double de = std::max(0.0, s.theta(1));
  s.mass_kg = ke / (w * w);
  s.damping_N_s_m = std::max(0.0, 2.0 * params_.zeta * ke / w - de);

  // Control law (3.2'), forward Euler to velocity and position references.
  s.acceleration_m_s2 = (reference.force_N - F - s.damping_N_s_m * s.velocity_m_s) / s.mass_kg;
  s.position_m += dt_s * s.velocity_m_s;
  const double v = s.velocity_m_s + dt_s * s.acceleration_m_s2;
  s.velocity_m_s = std::clamp(v, params_.min_velocity_m_s, params_.max_velocity_m_s);
  s.saturated = (s.velocity_m_s != v);
  return {s.velocity_m_s, s.position_m,
          s.saturated ? ControlStatus::kSaturated : ControlStatus::kOk};
}

}  // namespace testbed::controllers::force
