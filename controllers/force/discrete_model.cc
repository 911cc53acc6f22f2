#include "controllers/force/discrete_model.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace testbed::controllers::force {

DiscreteModel make_contact_servo_model(double stiffness_N_m, double damping_N_s_m,
                                       double servo_time_constant_s, int delay_samples,
                                       double dt_s) {
  if (!(dt_s > 0) || !(servo_time_constant_s >= 0) || delay_samples < 0) {
    throw std::invalid_argument("make_contact_servo_model: need dt > 0, tau >= 0, delay >= 0");
  }
  const int n = 2 + delay_samples;
  DiscreteModel m;
  m.dt_s = dt_s;
  m.A = Eigen::MatrixXd::Zero(n, n);
  m.B = Eigen::VectorXd::Zero(n);
  m.C = Eigen::RowVectorXd::Zero(n);
  const double tau = servo_time_constant_s;
  const double a = tau > 0 ? std::exp(-dt_s / tau) : 0.0;
  Eigen::Matrix2d phi;
  phi << 1.0, tau * (1.0 - a), 0.0, a;
  const Eigen::Vector2d gamma(tau > 0 ? dt_s - tau * (1.0 - a) : dt_s, 1.0 - a);
  m.A.topLeftCorner<2, 2>() = phi;
  if (delay_samples == 0) {
    m.B.head<2>() = gamma;
  } else {
    m.A.block(0, n - 1, 2, 1) = gamma;  // the plant is driven by u_{k-d}
    m.B(2) = 1.0;                       // u_k enters the delay line
    for (int j = 3; j < n; ++j) m.A(j, j - 1) = 1.0;
  }
  m.C(0) = stiffness_N_m;
  m.C(1) = damping_N_s_m;
  return m;
}

DiscreteModel make_arx_model(const std::vector<double>& a, const std::vector<double>& b,
                             double dt_s) {
  const int n = static_cast<int>(std::max(a.size(), b.size()));
  if (n == 0 || !(dt_s > 0)) throw std::invalid_argument("make_arx_model: empty model or dt <= 0");
  DiscreteModel m;
  m.dt_s = dt_s;
  m.A = Eigen::MatrixXd::Zero(n, n);
  m.B = Eigen::VectorXd::Zero(n);
  m.C = Eigen::RowVectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    m.A(i, 0) = i < static_cast<int>(a.size()) ? -a[i] : 0.0;
    if (i + 1 < n) m.A(i, i + 1) = 1.0;
    m.B(i) = i < static_cast<int>(b.size()) ? b[i] : 0.0;
  }
  m.C(0) = 1.0;
  return m;
}

SteadyStateTarget steady_state_target(const DiscreteModel& model, double reference,
                                      double input_disturbance) {
  const int n = model.states();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 1, n + 1);
  M.topLeftCorner(n, n) = model.A - Eigen::MatrixXd::Identity(n, n);
  M.topRightCorner(n, 1) = model.B;
  M.bottomLeftCorner(1, n) = model.C;
  Eigen::VectorXd rhs(n + 1);
  rhs.head(n) = -model.B * input_disturbance;
  rhs(n) = reference;
  const Eigen::VectorXd sol = M.completeOrthogonalDecomposition().solve(rhs);
  return {sol.head(n), sol(n)};
}

}  // namespace testbed::controllers::force
