#include "controllers/force/mpc.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "controllers/force/lqg.h"

namespace testbed::controllers::force {

Mpc::Mpc(DiscreteModel model, MpcParams params) : model_(std::move(model)), params_(params) {
  const MpcParams& p = params_;
  const int n = model_.states();
  const int np = p.prediction_horizon;
  const int nc = p.control_horizon;
  if (n == 0 || np < 1 || nc < 1 || nc > np) {
    throw std::invalid_argument("Mpc: need a model and 1 <= control_horizon <= prediction_horizon");
  }
  if (!(p.output_weight > 0 && p.input_weight >= 0 && p.input_rate_weight >= 0 &&
        p.measurement_noise_N2 > 0 && p.process_noise >= 0 && p.disturbance_noise > 0)) {
    throw std::invalid_argument("Mpc: bad weights or noise levels");
  }
  if (!(p.min_velocity_m_s <= 0.0 && p.max_velocity_m_s >= 0.0 && p.max_acceleration_m_s2 > 0)) {
    throw std::invalid_argument("Mpc: need min_velocity <= 0 <= max_velocity, acceleration > 0");
  }
  // Augmented model with an input disturbance.
  Aa_ = Eigen::MatrixXd::Zero(n + 1, n + 1);
  Aa_.topLeftCorner(n, n) = model_.A;
  Aa_.topRightCorner(n, 1) = model_.B;
  Aa_(n, n) = 1.0;
  Ba_ = Eigen::VectorXd::Zero(n + 1);
  Ba_.head(n) = model_.B;
  Ca_ = Eigen::RowVectorXd::Zero(n + 1);
  Ca_.head(n) = model_.C;

  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(n + 1, n + 1);
  W.topLeftCorner(n, n) = p.process_noise * model_.B * model_.B.transpose() +
                          p.state_noise * Eigen::MatrixXd::Identity(n, n);
  W(n, n) = p.disturbance_noise;
  kalman_gain_ = design_kalman(Aa_, Ca_, W, p.measurement_noise_N2).gain;

  // Condensed prediction.
  phi_ = Eigen::MatrixXd::Zero(np, n + 1);
  theta_ = Eigen::MatrixXd::Zero(np, nc);
  std::vector<double> markov(np);  // Ca Aa^i Ba
  Eigen::RowVectorXd CaAi = Ca_;
  for (int i = 0; i < np; ++i) {
    markov[i] = CaAi.dot(Ba_);
    CaAi = CaAi * Aa_;
    phi_.row(i) = CaAi;
  }
  for (int i = 1; i <= np; ++i) {
    for (int j = 0; j < i; ++j) theta_(i - 1, std::min(j, nc - 1)) += markov[i - 1 - j];
  }
  Eigen::MatrixXd Dm = Eigen::MatrixXd::Identity(nc, nc);
  for (int j = 1; j < nc; ++j) Dm(j, j - 1) = -1.0;
  H_ = 2.0 * (p.output_weight * theta_.transpose() * theta_ +
              p.input_weight * Eigen::MatrixXd::Identity(nc, nc) +
              p.input_rate_weight * Dm.transpose() * Dm);
  theta_t_ones_ = p.output_weight * theta_.transpose() * Eigen::VectorXd::Ones(np);
  theta_t_phi_ = p.output_weight * theta_.transpose() * phi_;

  // Constraint rows (finite bounds only).
  std::vector<std::pair<int, int>> rows;
  for (int j = 0; j < nc; ++j) {
    if (std::isfinite(p.max_velocity_m_s)) rows.push_back({0, j});
    if (std::isfinite(p.min_velocity_m_s)) rows.push_back({1, j});
    if (std::isfinite(p.max_acceleration_m_s2)) {
      rows.push_back({2, j});
      rows.push_back({3, j});
    }
  }
  const int m = static_cast<int>(rows.size());
  G_ = Eigen::MatrixXd::Zero(m, nc);
  row_kind_.resize(m);
  row_move_.resize(m);
  for (int r = 0; r < m; ++r) {
    const auto [kind, j] = rows[r];
    row_kind_(r) = kind;
    row_move_(r) = j;
    const double sign = (kind == 0 || kind == 2) ? 1.0 : -1.0;
    G_(r, j) = sign;
    if (kind >= 2 && j > 0) G_(r, j - 1) = -sign;
  }
  qp_ = DualGradientQp(H_, G_);

  const SteadyStateTarget tr = steady_state_target(model_, 1.0, 0.0);
  const SteadyStateTarget td = steady_state_target(model_, 0.0, 1.0);
  u_s_per_r_ = tr.u;
  u_s_per_d_ = td.u;

  state_.x_prior = Eigen::VectorXd::Zero(n + 1);
  state_.x_filtered = Eigen::VectorXd::Zero(n + 1);
  state_.dual = Eigen::VectorXd::Zero(m);
  state_.plan_m_s = Eigen::VectorXd::Zero(nc);
}

ForceCommand Mpc::update(const ForceMeasurement& measurement, const ForceReference& reference,
                         double dt_s) {
  MpcState& s = state_;
  const MpcParams& p = params_;
  // One step of the design model per sample within a factor of two of its period (jitter on
  // hardware, see Lqg::update); further off is refused.
  if (!std::isfinite(measurement.force_N) || !std::isfinite(reference.force_N) ||
      !(dt_s > 0.5 * model_.dt_s && dt_s < 2.0 * model_.dt_s)) {
    return {s.velocity_m_s, s.position_m, ControlStatus::kInvalidInput};
  }
  const int n = model_.states();
  const int nc = p.control_horizon;
  const double r = reference.force_N;
  const double u_prev = s.velocity_m_s;

  s.x_filtered = s.x_prior + kalman_gain_ * (measurement.force_N - Ca_.dot(s.x_prior));
  const double d = s.x_filtered(n);
  s.target_input_m_s = u_s_per_r_ * r + u_s_per_d_ * d;

  Eigen::VectorXd f = 2.0 * (theta_t_phi_ * s.x_filtered - r * theta_t_ones_);
  f.array() -= 2.0 * p.input_weight * s.target_input_m_s;
  f(0) -= 2.0 * p.input_rate_weight * u_prev;

  const double du = p.max_acceleration_m_s2 * dt_s;
  const Eigen::Index m = G_.rows();
  Eigen::VectorXd h(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const bool first = row_move_(i) == 0;
    switch (row_kind_(i)) {
      case 0:
        h(i) = p.max_velocity_m_s;
        break;
      case 1:
        h(i) = -p.min_velocity_m_s;
        break;
      case 2:
        h(i) = du + (first ? u_prev : 0.0);
        break;
      default:
        h(i) = du - (first ? u_prev : 0.0);
        break;
    }
  }
  // Warm start: the previous dual shifted one move forward (the last move's duals repeated).
  Eigen::VectorXd warm = s.dual;
  if (warm.size() == m && m > 0) {
    const int per_move = static_cast<int>(m / nc);
    for (Eigen::Index i = 0; i + per_move < m; ++i) warm(i) = s.dual(i + per_move);
  }
  const QpResult qp = qp_.solve(f, h, warm, p.qp);
  s.dual = qp.dual;
  s.plan_m_s = qp.z;
  s.qp_iterations = qp.iterations;
  s.qp_polish_steps = qp.polish_steps;
  s.kkt_residual = qp.kkt_residual;
  s.converged = qp.converged;

  const double lo = std::max(p.min_velocity_m_s, u_prev - du);
  const double hi = std::min(p.max_velocity_m_s, u_prev + du);
  const double u = std::clamp(qp.z(0), lo, hi);
  s.clip_m_s = std::abs(u - qp.z(0));
  s.saturated = (u <= lo + 1e-12 || u >= hi - 1e-12);

  s.x_prior = Aa_ * s.x_filtered + Ba_ * u;
  s.velocity_m_s = u;
  s.position_m += dt_s * u;
  ControlStatus status = ControlStatus::kOk;
  if (!qp.converged) {
    status = ControlStatus::kNotConverged;
  } else if (s.saturated) {
    status = ControlStatus::kSaturated;
  }
  return {u, s.position_m, status};
}

}  // namespace testbed::controllers::force
