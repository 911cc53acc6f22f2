#include "sysid/armax.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <ceres/ceres.h>
#include <Eigen/QR>

#include "sysid/arx.h"

namespace testbed::sysid {
namespace {

// All one-step prediction errors as one residual block with an analytic Jacobian. With
// eps(t) = y(t) + sum a_i y(t-i) - sum b_j u(t-nk-j) - sum c_i eps(t-i):
//   d eps(t)/d a_i =  y(t-i)      - sum_m c_m d eps(t-m)/d a_i
//   d eps(t)/d b_j = -u(t-nk-j)   - sum_m c_m d eps(t-m)/d b_j
//   d eps(t)/d c_i = -eps(t-i)    - sum_m c_m d eps(t-m)/d c_i
// i.e. the regressors filtered by 1/C, all zero before the startup samples.
class PredictionErrorCost final : public ceres::CostFunction {
 public:
  PredictionErrorCost(const ModelOrders& orders, const IoData& data, double max_c_root_modulus)
      : orders_(orders),
        data_(data),
        max_c_root_modulus_(max_c_root_modulus),
        start_(orders.startup_samples()) {
    set_num_residuals(static_cast<int>(data.y.size()) - start_);
    mutable_parameter_block_sizes()->push_back(orders.parameter_count());
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int na = orders_.na, nb = orders_.nb, nc = orders_.nc, nk = orders_.nk;
    const int n_theta = orders_.parameter_count();
    const double* theta = parameters[0];
    const double* c = theta + na + nb;  // c1..c_nc
    Eigen::VectorXd c_poly(nc + 1);
    c_poly(0) = 1.0;
    for (int i = 0; i < nc; ++i) c_poly(i + 1) = c[i];
    // Unstable 1/C would make the predictor diverge: refuse the step.
    if (max_root_modulus(c_poly) >= max_c_root_modulus_) return false;

    const Eigen::Index n = data_.y.size();
    const auto& y = data_.y;
    const auto& u = data_.u;
    Eigen::VectorXd eps = Eigen::VectorXd::Zero(n);
    const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    // Gradient history, row t = d eps(t)/d theta (kept for all t because of the 1/C recursion).
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> psi;
    if (want_jacobian) psi.setZero(n, n_theta);
    for (Eigen::Index t = start_; t < n; ++t) {
      double value = y(t);
      for (int i = 1; i <= na; ++i) value += theta[i - 1] * y(t - i);
      for (int j = 0; j < nb; ++j) value -= theta[na + j] * u(t - nk - j);
      for (int i = 1; i <= nc; ++i) value -= c[i - 1] * eps(t - i);
      eps(t) = value;
      residuals[t - start_] = value;
      if (!want_jacobian) continue;
      auto row = psi.row(t);
      for (int i = 1; i <= na; ++i) row(i - 1) = y(t - i);
      for (int j = 0; j < nb; ++j) row(na + j) = -u(t - nk - j);
      for (int i = 1; i <= nc; ++i) row(na + nb + i - 1) = -eps(t - i);
      for (int m = 1; m <= nc; ++m) row -= c[m - 1] * psi.row(t - m);
    }
    if (want_jacobian) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          jacobians[0], n - start_, n_theta) = psi.bottomRows(n - start_);
    }
    return true;
  }

 private:
  ModelOrders orders_;
  const IoData& data_;
  double max_c_root_modulus_;
  int start_;
};

double mean_squared_prediction_error(const PolynomialModel& model, const IoData& data) {
  const int start = model.orders().startup_samples();
  const Eigen::VectorXd eps = model.prediction_errors(data.u, data.y);
  return eps.tail(eps.size() - start).squaredNorm() / static_cast<double>(eps.size() - start);
}

}  // namespace

ArmaxEstimator::ArmaxEstimator(ModelOrders orders, ArmaxEstimatorOptions options)
    : orders_(orders), options_(options) {
  if (orders_.na < 0 || orders_.nb < 0 || orders_.nc < 0 || orders_.nk < 0) {
    throw std::invalid_argument("ARMAX orders must be >= 0");
  }
}

PolynomialModel ArmaxEstimator::initial_estimate(const IoData& data) const {
  ModelOrders arx_orders = orders_;
  arx_orders.nc = 0;
  if (orders_.nc == 0) return ArxEstimator(arx_orders).fit(data);

  // Stage 1: a long ARX whitens the output; its equation errors approximate e(t).
  const int high_order = options_.high_order_arx > 0 ? options_.high_order_arx
                                                     : std::max(20, 2 * orders_.parameter_count());
  const ModelOrders long_orders{high_order, high_order, 0, orders_.nk};
  const PolynomialModel long_arx = ArxEstimator(long_orders).fit(data);
  const Eigen::VectorXd innovations = long_arx.prediction_errors(data.u, data.y);

  // Stage 2: y regressed on lagged y, u and the innovations (linear in a, b, c).
  const Eigen::Index start =
      std::max(orders_.startup_samples(), long_orders.startup_samples() + orders_.nc);
  const Eigen::Index rows = data.y.size() - start;
  if (rows <= orders_.parameter_count()) {
    throw std::invalid_argument("too few samples for the ARMAX orders");
  }
  Eigen::MatrixXd phi(rows, orders_.parameter_count());
  for (int i = 1; i <= orders_.na; ++i) phi.col(i - 1) = -data.y.segment(start - i, rows);
  for (int j = 0; j < orders_.nb; ++j) {
    phi.col(orders_.na + j) = data.u.segment(start - orders_.nk - j, rows);
  }
  for (int i = 1; i <= orders_.nc; ++i) {
    phi.col(orders_.na + orders_.nb + i - 1) = innovations.segment(start - i, rows);
  }
  const Eigen::VectorXd theta = phi.colPivHouseholderQr().solve(data.y.tail(rows));
  PolynomialModel start_model =
      PolynomialModel::from_parameters(orders_, theta, data.sample_time_s);
  // Strictly inside the bound the cost enforces, so the first evaluation is accepted.
  const Eigen::VectorXd c_stable =
      stabilised_monic_polynomial(start_model.c(), 0.98 * options_.max_c_root_modulus);
  start_model =
      PolynomialModel(start_model.a(), start_model.b(), c_stable, orders_.nk, data.sample_time_s);
  start_model.set_noise_variance(mean_squared_prediction_error(start_model, data));
  return start_model;
}

PolynomialModel ArmaxEstimator::fit(const IoData& data, ArmaxFitReport* report) const {
  PolynomialModel start_model = initial_estimate(data);
  if (orders_.nc == 0) {
    if (report != nullptr) {
      *report = {0, true, start_model.noise_variance(), start_model.noise_variance()};
    }
    return start_model;
  }
  std::vector<double> theta(orders_.parameter_count());
  Eigen::VectorXd::Map(theta.data(), orders_.parameter_count()) = start_model.parameters();

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(new PredictionErrorCost(orders_, data, options_.max_c_root_modulus),
                           nullptr, theta.data());
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options_.max_iterations;
  solver_options.function_tolerance = options_.function_tolerance;
  solver_options.parameter_tolerance = options_.parameter_tolerance;
  solver_options.gradient_tolerance = options_.gradient_tolerance;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  solver_options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);

  PolynomialModel model = PolynomialModel::from_parameters(
      orders_, Eigen::Map<const Eigen::VectorXd>(theta.data(), orders_.parameter_count()),
      data.sample_time_s);
  model.set_noise_variance(mean_squared_prediction_error(model, data));
  if (report != nullptr) {
    report->iterations = static_cast<int>(summary.iterations.size());
    report->converged = summary.termination_type == ceres::CONVERGENCE;
    report->initial_loss = start_model.noise_variance();
    report->final_loss = model.noise_variance();
  }
  return model;
}

}  // namespace testbed::sysid
