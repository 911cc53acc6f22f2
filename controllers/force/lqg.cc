#include "controllers/force/lqg.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace testbed::controllers::force {

KalmanDesign design_kalman(const Eigen::MatrixXd& A, const Eigen::RowVectorXd& C,
                           const Eigen::MatrixXd& W, double V) {
  KalmanDesign out;
  out.dare = solve_dare(A.transpose(), C.transpose(), W, Eigen::MatrixXd::Constant(1, 1, V));
  const Eigen::MatrixXd& P = out.dare.X;
  out.gain = P * C.transpose() / (C * P * C.transpose() + V);
  return out;
}

Lqg design_lqg(const DiscreteModel& model, const LqgWeights& w, const LqgLimits& limits) {
  if (!(w.output_weight >= 0 && w.integral_weight > 0 && w.input_weight > 0 &&
        w.process_noise >= 0 && w.state_noise >= 0 && w.measurement_noise_N2 > 0)) {
    throw std::invalid_argument("design_lqg: need qy >= 0, qi > 0, ru > 0, noises >= 0, rv > 0");
  }
  const int n = model.states();
  const double dt = model.dt_s;
  Eigen::MatrixXd Aa = Eigen::MatrixXd::Zero(n + 1, n + 1);
  Aa.topLeftCorner(n, n) = model.A;
  Aa.bottomLeftCorner(1, n) = -dt * model.C;
  Aa(n, n) = 1.0;
  Eigen::MatrixXd Ba = Eigen::MatrixXd::Zero(n + 1, 1);
  Ba.topRows(n) = model.B;
  Eigen::MatrixXd Qa = Eigen::MatrixXd::Zero(n + 1, n + 1);
  Qa.topLeftCorner(n, n) = w.output_weight * model.C.transpose() * model.C;
  Qa(n, n) = w.integral_weight;
  const Eigen::MatrixXd Ra = Eigen::MatrixXd::Constant(1, 1, w.input_weight);

  LqgDesign d;
  d.model = model;
  d.lqr = solve_dare(Aa, Ba, Qa, Ra);
  d.state_gain = d.lqr.K.leftCols(n);
  d.integral_gain = d.lqr.K(0, n);

  const Eigen::MatrixXd W = w.process_noise * model.B * model.B.transpose() +
                            w.state_noise * Eigen::MatrixXd::Identity(n, n);
  KalmanDesign kf = design_kalman(model.A, model.C, W, w.measurement_noise_N2);
  d.kalman_gain = kf.gain;
  d.kalman = kf.dare;

  const SteadyStateTarget t = steady_state_target(model, 1.0);
  d.target_x_per_N = t.x;
  d.target_u_per_N = t.u;
  return Lqg(std::move(d), limits);
}

Lqg::Lqg(LqgDesign design, LqgLimits limits) : design_(std::move(design)), limits_(limits) {
  const int n = design_.model.states();
  if (n == 0 || design_.state_gain.size() != n || design_.kalman_gain.size() != n ||
      design_.target_x_per_N.size() != n) {
    throw std::invalid_argument("Lqg: design dimensions do not match the model");
  }
  if (!(limits_.min_velocity_m_s <= 0.0 && limits_.max_velocity_m_s >= 0.0)) {
    throw std::invalid_argument("Lqg: need min_velocity_m_s <= 0 <= max_velocity_m_s");
  }
  state_.x_prior = Eigen::VectorXd::Zero(n);
  state_.x_filtered = Eigen::VectorXd::Zero(n);
}

ForceCommand Lqg::update(const ForceMeasurement& measurement, const ForceReference& reference,
                         double dt_s) {
  LqgState& s = state_;
  const DiscreteModel& m = design_.model;
  // The design is discrete at its own period. On hardware the measured dt jitters around it: a
  // sample within a factor of two is taken as one step of the model (the jitter is model error;
  // the integral and the position use the real dt); further off is refused.
  if (!std::isfinite(measurement.force_N) || !std::isfinite(reference.force_N) ||
      !(dt_s > 0.5 * m.dt_s && dt_s < 2.0 * m.dt_s)) {
    return {s.velocity_m_s, s.position_m, ControlStatus::kInvalidInput};
  }
  const double y = measurement.force_N;
  const double r = reference.force_N;
  s.innovation_N = y - m.C.dot(s.x_prior);
  s.x_filtered = s.x_prior + design_.kalman_gain * s.innovation_N;

  const double v = design_.target_u_per_N * r -
                   design_.state_gain.dot(s.x_filtered - design_.target_x_per_N * r) -
                   design_.integral_gain * s.integral_N_s;
  const double u = std::clamp(v, limits_.min_velocity_m_s, limits_.max_velocity_m_s);
  s.saturated = (u != v);
  const double e = r - y;
  // The integral's effect on u is -Li q: it pushes u up when -Li e > 0.
  const double push = -design_.integral_gain * e;
  const bool pushes_out = (v > u && push > 0.0) || (v < u && push < 0.0);
  if (!pushes_out) s.integral_N_s += dt_s * e;

  s.x_prior = m.A * s.x_filtered + m.B * u;
  s.velocity_m_s = u;
  s.position_m += dt_s * u;
  return {u, s.position_m, s.saturated ? ControlStatus::kSaturated : ControlStatus::kOk};
}

}  // namespace testbed::controllers::force
