#pragma once
// Polynomial calibration from raw sensor readings x (ADC counts, volts, uncalibrated sensor
// units) to reference forces y in newtons, by least squares (thesis 3.5: the Optoforce fit and
// the Arduino sensor's first-degree fit against a kitchen scale, y = grams * 9.81 / 1000).
//
//   y ~ p(x) = sum_{k=0}^{d} a_k u^k,   u = (x - centre) / half_span,
//   centre = (x_max + x_min) / 2, half_span = (x_max - x_min) / 2,
//
// so u is in [-1, 1] and the scaled Vandermonde matrix V_{ik} = u_i^k is well conditioned.
// a = argmin ||V a - y||_2 is solved by column-pivoting Householder QR of V (Eigen); a rank below
// d + 1 (fewer than d + 1 distinct readings) is rejected. The residual RMS is
// sqrt((1/N) sum_i (y_i - p(x_i))^2). power_coefficients() expands p back to the raw variable,
// p(x) = sum_k c_k x^k, for comparison with a hand formula (the expansion is worse conditioned
// than the scaled form; evaluate() always uses the scaled form, by Horner's rule).
#include <vector>

#include <Eigen/Core>

namespace testbed::sensing {

class PolynomialCalibration {
 public:
  // Least-squares fit of degree degree >= 0. Throws std::invalid_argument for mismatched or
  // non-finite inputs, a negative degree, or fewer than degree + 1 distinct readings.
  static PolynomialCalibration fit(const std::vector<double>& raw,
                                   const std::vector<double>& reference_n, int degree);

  // From coefficients c_k of the raw variable (p(x) = sum c_k x^k); centre 0, half span 1.
  static PolynomialCalibration from_power_coefficients(const Eigen::VectorXd& coefficients);

  double evaluate(double raw) const;  // p(x), newtons
  std::vector<double> evaluate(const std::vector<double>& raw) const;

  // RMS of reference_n - p(raw) over a data set (sizes must match, non-empty).
  double residual_rms_n(const std::vector<double>& raw,
                        const std::vector<double>& reference_n) const;
  // The residual RMS over the fitting data (0 for from_power_coefficients()).
  double fit_residual_rms_n() const { return fit_residual_rms_n_; }

  int degree() const { return static_cast<int>(scaled_coefficients_.size()) - 1; }
  const Eigen::VectorXd& scaled_coefficients() const { return scaled_coefficients_; }  // a_k
  double centre() const { return centre_; }
  double half_span() const { return half_span_; }
  Eigen::VectorXd power_coefficients() const;  // c_k, k = 0..d

 private:
  Eigen::VectorXd scaled_coefficients_;
  double centre_ = 0.0;
  double half_span_ = 1.0;
  double fit_residual_rms_n_ = 0.0;
};

}  // namespace testbed::sensing
