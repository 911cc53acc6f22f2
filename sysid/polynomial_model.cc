#include "sysid/polynomial_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

namespace testbed::sysid {

int ModelOrders::startup_samples() const { return std::max({na, nk + nb - 1, nc, 0}); }

std::string ModelOrders::to_string() const { return fmt::format("[{} {} {} {}]", na, nb, nc, nk); }

std::vector<std::complex<double>> monic_polynomial_roots(const Eigen::VectorXd& p) {
  const int n = static_cast<int>(p.size()) - 1;
  if (n <= 0) return {};
  // Companion matrix of z^n + p1 z^(n-1) + ... + pn, whose eigenvalues are the roots in z.
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  companion.row(0) = -p.tail(n).transpose();
  if (n > 1) companion.bottomLeftCorner(n - 1, n - 1).setIdentity();
  Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, /*computeEigenvectors=*/false);
  std::vector<std::complex<double>> roots(n);
  for (int i = 0; i < n; ++i) roots[i] = solver.eigenvalues()(i);
  return roots;
}

double max_root_modulus(const Eigen::VectorXd& p) {
  double modulus = 0.0;
  for (const auto& root : monic_polynomial_roots(p)) modulus = std::max(modulus, std::abs(root));
  return modulus;
}

Eigen::VectorXd stabilised_monic_polynomial(const Eigen::VectorXd& p, double max_modulus) {
  const auto roots = monic_polynomial_roots(p);
  // Expand prod (1 - r z^-1) in complex arithmetic; conjugate pairs make the result real.
  Eigen::VectorXcd expanded = Eigen::VectorXcd::Zero(p.size());
  expanded(0) = 1.0;
  int degree = 0;
  for (auto root : roots) {
    if (std::abs(root) > 1.0) root = 1.0 / std::conj(root);
    if (std::abs(root) > max_modulus) root *= max_modulus / std::abs(root);
    ++degree;
    for (int i = degree; i >= 1; --i) expanded(i) -= root * expanded(i - 1);
  }
  return expanded.real();
}

PolynomialModel::PolynomialModel(Eigen::VectorXd a, Eigen::VectorXd b, Eigen::VectorXd c, int nk,
                                 double sample_time_s)
    : a_(std::move(a)), b_(std::move(b)), c_(std::move(c)), nk_(nk), sample_time_s_(sample_time_s) {
  if (a_.size() < 1 || a_(0) != 1.0) throw std::invalid_argument("A must be monic: a(0) = 1");
  if (c_.size() < 1 || c_(0) != 1.0) throw std::invalid_argument("C must be monic: c(0) = 1");
  if (nk_ < 0) throw std::invalid_argument("input delay nk must be >= 0");
}

PolynomialModel PolynomialModel::from_parameters(const ModelOrders& orders,
                                                 const Eigen::VectorXd& theta,
                                                 double sample_time_s) {
  if (theta.size() != orders.parameter_count()) {
    throw std::invalid_argument("parameter vector length does not match the orders");
  }
  Eigen::VectorXd a(orders.na + 1), c(orders.nc + 1);
  a << 1.0, theta.head(orders.na);
  c << 1.0, theta.tail(orders.nc);
  return PolynomialModel(std::move(a), theta.segment(orders.na, orders.nb), std::move(c), orders.nk,
                         sample_time_s);
}

Eigen::VectorXd PolynomialModel::parameters() const {
  const ModelOrders o = orders();
  Eigen::VectorXd theta(o.parameter_count());
  theta << a_.tail(o.na), b_, c_.tail(o.nc);
  return theta;
}

ModelOrders PolynomialModel::orders() const {
  return {static_cast<int>(a_.size()) - 1, static_cast<int>(b_.size()),
          static_cast<int>(c_.size()) - 1, nk_};
}

Eigen::VectorXd PolynomialModel::simulate(const Eigen::VectorXd& u,
                                          const Eigen::VectorXd& e) const {
  const bool noisy = e.size() > 0;
  if (noisy && e.size() != u.size()) throw std::invalid_argument("u and e lengths differ");
  const Eigen::Index n = u.size();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  for (Eigen::Index t = 0; t < n; ++t) {
    double value = noisy ? e(t) : 0.0;
    for (Eigen::Index i = 1; i < a_.size() && i <= t; ++i) value -= a_(i) * y(t - i);
    for (Eigen::Index j = 0; j < b_.size(); ++j) {
      const Eigen::Index lag = nk_ + j;
      if (lag <= t) value += b_(j) * u(t - lag);
    }
    if (noisy) {
      for (Eigen::Index i = 1; i < c_.size() && i <= t; ++i) value += c_(i) * e(t - i);
    }
    y(t) = value;
  }
  return y;
}

Eigen::VectorXd PolynomialModel::simulate_from(const Eigen::VectorXd& u,
                                               const Eigen::VectorXd& y_measured) const {
  if (u.size() != y_measured.size()) throw std::invalid_argument("u and y lengths differ");
  const Eigen::Index n = u.size();
  const Eigen::Index start = std::min<Eigen::Index>(orders().startup_samples(), n);
  Eigen::VectorXd y = y_measured;
  for (Eigen::Index t = start; t < n; ++t) {
    double value = 0.0;
    for (Eigen::Index i = 1; i < a_.size(); ++i) value -= a_(i) * y(t - i);
    for (Eigen::Index j = 0; j < b_.size(); ++j) value += b_(j) * u(t - nk_ - j);
    y(t) = value;
  }
  return y;
}

Eigen::VectorXd PolynomialModel::prediction_errors(const Eigen::VectorXd& u,
                                                   const Eigen::VectorXd& y) const {
  if (u.size() != y.size()) throw std::invalid_argument("u and y lengths differ");
  const Eigen::Index n = y.size();
  Eigen::VectorXd eps = Eigen::VectorXd::Zero(n);
  for (Eigen::Index t = orders().startup_samples(); t < n; ++t) {
    double value = y(t);
    for (Eigen::Index i = 1; i < a_.size(); ++i) value += a_(i) * y(t - i);
    for (Eigen::Index j = 0; j < b_.size(); ++j) value -= b_(j) * u(t - nk_ - j);
    for (Eigen::Index i = 1; i < c_.size(); ++i) value -= c_(i) * eps(t - i);
    eps(t) = value;
  }
  return eps;
}

Eigen::VectorXd PolynomialModel::predict(const Eigen::VectorXd& u, const Eigen::VectorXd& y,
                                         int horizon_samples) const {
  if (horizon_samples < 1) throw std::invalid_argument("prediction horizon must be >= 1");
  const Eigen::Index n = y.size();
  const Eigen::Index start = orders().startup_samples();
  if (horizon_samples >= n - start) return simulate_from(u, y);
  const Eigen::VectorXd eps = prediction_errors(u, y);
  const Eigen::Index k = horizon_samples;
  // Window of predicted outputs for the k samples after the last known one.
  Eigen::VectorXd window(k);
  Eigen::VectorXd y_hat = y;
  for (Eigen::Index t = start; t < n; ++t) {
    const Eigen::Index last_known = t - k;  // measured y and eps known up to here
    const Eigen::Index first = std::max(last_known + 1, start);
    // Before `first` the outputs are measured (or initial conditions before `start`).
    auto past_y = [&](Eigen::Index s) { return s >= first ? window(s - first) : y(s); };
    auto past_e = [&](Eigen::Index s) { return s > last_known ? 0.0 : eps(s); };
    for (Eigen::Index s = first; s <= t; ++s) {
      double value = 0.0;
      for (Eigen::Index i = 1; i < a_.size(); ++i) value -= a_(i) * past_y(s - i);
      for (Eigen::Index j = 0; j < b_.size(); ++j) value += b_(j) * u(s - nk_ - j);
      for (Eigen::Index i = 1; i < c_.size(); ++i) value += c_(i) * past_e(s - i);
      window(s - first) = value;
    }
    y_hat(t) = window(t - first);
  }
  return y_hat;
}

std::string PolynomialModel::to_string() const {
  auto poly = [](const Eigen::VectorXd& p, int first_power) {
    std::string text;
    for (Eigen::Index i = 0; i < p.size(); ++i) {
      text += fmt::format("{}{:+.6g} z^-{}", i == 0 ? "" : " ", p(i), first_power + i);
    }
    return text;
  };
  return fmt::format("A = {}\nB = {}\nC = {}\nTs = {} s, noise variance = {:.4g}", poly(a_, 0),
                     poly(b_, nk_), poly(c_, 0), sample_time_s_, noise_variance_);
}

}  // namespace testbed::sysid
