#include "sensing/polynomial_calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/QR>

namespace testbed::sensing {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("PolynomialCalibration: " + message);
}

}  // namespace

PolynomialCalibration PolynomialCalibration::fit(const std::vector<double>& raw,
                                                 const std::vector<double>& reference_n,
                                                 int degree) {
  require(degree >= 0, "degree must be >= 0, got " + std::to_string(degree));
  require(raw.size() == reference_n.size(),
          "raw (" + std::to_string(raw.size()) + ") and reference_n (" +
              std::to_string(reference_n.size()) + ") differ in length");
  const std::size_t n = raw.size();
  const std::size_t columns = static_cast<std::size_t>(degree) + 1;
  require(n >= columns, "degree " + std::to_string(degree) + " needs at least " +
                            std::to_string(columns) + " readings, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    require(std::isfinite(raw[i]) && std::isfinite(reference_n[i]),
            "non-finite value at index " + std::to_string(i));
  }

  const auto [min_it, max_it] = std::minmax_element(raw.begin(), raw.end());
  PolynomialCalibration calibration;
  calibration.centre_ = 0.5 * (*max_it + *min_it);
  calibration.half_span_ = 0.5 * (*max_it - *min_it);
  if (calibration.half_span_ <= 0.0) calibration.half_span_ = 1.0;  // all readings equal

  Eigen::MatrixXd vandermonde(n, columns);
  Eigen::VectorXd y(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = (raw[i] - calibration.centre_) / calibration.half_span_;
    double power = 1.0;
    for (std::size_t k = 0; k < columns; ++k) {
      vandermonde(i, k) = power;
      power *= u;
    }
    y(i) = reference_n[i];
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(vandermonde);
  qr.setThreshold(1e-12);
  require(qr.rank() == static_cast<Eigen::Index>(columns),
          "degree " + std::to_string(degree) + " needs at least " + std::to_string(columns) +
              " distinct readings (Vandermonde rank " + std::to_string(qr.rank()) + ")");
  calibration.scaled_coefficients_ = qr.solve(y);
  const Eigen::VectorXd residual = y - vandermonde * calibration.scaled_coefficients_;
  calibration.fit_residual_rms_n_ = std::sqrt(residual.squaredNorm() / static_cast<double>(n));
  return calibration;
}

PolynomialCalibration PolynomialCalibration::from_power_coefficients(
    const Eigen::VectorXd& coefficients) {
  require(coefficients.size() >= 1, "at least one coefficient is needed");
  require(coefficients.allFinite(), "coefficients must be finite");
  PolynomialCalibration calibration;
  calibration.scaled_coefficients_ = coefficients;
  return calibration;
}

double PolynomialCalibration::evaluate(double raw) const {
  const double u = (raw - centre_) / half_span_;
  double value = 0.0;
  for (Eigen::Index k = scaled_coefficients_.size() - 1; k >= 0; --k) {
    value = value * u + scaled_coefficients_(k);
  }
  return value;
}

std::vector<double> PolynomialCalibration::evaluate(const std::vector<double>& raw) const {
  std::vector<double> out;
  out.reserve(raw.size());
  for (double x : raw) out.push_back(evaluate(x));
  return out;
}

double PolynomialCalibration::residual_rms_n(const std::vector<double>& raw,
                                             const std::vector<double>& reference_n) const {
  require(raw.size() == reference_n.size() && !raw.empty(),
          "residual_rms_n needs equal, non-zero lengths");
  double sum = 0.0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const double e = reference_n[i] - evaluate(raw[i]);
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(raw.size()));
}

Eigen::VectorXd PolynomialCalibration::power_coefficients() const {
  // p(x) = sum_k a_k ((x - c) / s)^k. basis holds the coefficients of ((x - c) / s)^k in x.
  const Eigen::Index columns = scaled_coefficients_.size();
  Eigen::VectorXd result = Eigen::VectorXd::Zero(columns);
  Eigen::VectorXd basis = Eigen::VectorXd::Zero(columns);
  basis(0) = 1.0;
  for (Eigen::Index k = 0; k < columns; ++k) {
    result += scaled_coefficients_(k) * basis;
    // basis <- basis * (x - c) / s
    Eigen::VectorXd next = Eigen::VectorXd::Zero(columns);
    for (Eigen::Index j = 0; j + 1 < columns; ++j) {
      next(j + 1) += basis(j) / half_span_;
      next(j) -= basis(j) * centre_ / half_span_;
    }
    basis = next;
  }
  return result;
}

}  // namespace testbed::sensing
