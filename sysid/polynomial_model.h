#pragma once
// Discrete-time single-input single-output polynomial model (MATLAB idpoly convention):
//
//   A(q) y(t) = B(q) u(t - nk) + C(q) e(t)
//   A(q) = 1 + a1 q^-1 + ... + a_na q^-na
//   B(q) = b0 + b1 q^-1 + ... + b_{nb-1} q^-(nb-1)        (so b0 multiplies u(t - nk))
//   C(q) = 1 + c1 q^-1 + ... + c_nc q^-nc
//
// with e(t) white noise of variance noise_variance. C = 1 is the ARX structure. Everything
// before t = 0 is unknown; see startup_samples() for how each operation treats it.
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace testbed::sysid {

struct ModelOrders {
  int na = 0;  // number of A coefficients after the leading 1
  int nb = 0;  // number of B coefficients
  int nc = 0;  // number of C coefficients after the leading 1
  int nk = 0;  // input delay in samples

  int parameter_count() const { return na + nb + nc; }
  // The first sample index at which every regressor (y, u and e lags) exists.
  int startup_samples() const;
  std::string to_string() const;  // "[na nb nc nk]" as in the thesis's order table
  bool operator==(const ModelOrders&) const = default;
};

// Roots (in z) of the monic polynomial 1 + p1 z^-1 + ... + pn z^-n, given p = [1, p1, .., pn].
std::vector<std::complex<double>> monic_polynomial_roots(const Eigen::VectorXd& p);

// Largest root modulus of a monic polynomial; 0 for a constant.
double max_root_modulus(const Eigen::VectorXd& p);

// Makes a monic polynomial minimum phase: roots outside the unit circle are reflected to 1/conj,
// then all roots are pulled inside radius max_modulus. The spectrum C(z)C(1/z) of the noise is
// unchanged by the reflection up to a gain, which is why PEM may use it as a starting point.
Eigen::VectorXd stabilised_monic_polynomial(const Eigen::VectorXd& p, double max_modulus);

class PolynomialModel {
 public:
  PolynomialModel() = default;
  // a = [1, a1..a_na], b = [b0..b_{nb-1}], c = [1, c1..c_nc]; a(0) and c(0) must be 1.
  PolynomialModel(Eigen::VectorXd a, Eigen::VectorXd b, Eigen::VectorXd c, int nk,
                  double sample_time_s);
  // theta = [a1..a_na, b0..b_{nb-1}, c1..c_nc], the layout the estimators use.
  static PolynomialModel from_parameters(const ModelOrders& orders, const Eigen::VectorXd& theta,
                                         double sample_time_s);

  Eigen::VectorXd parameters() const;
  ModelOrders orders() const;
  const Eigen::VectorXd& a() const { return a_; }
  const Eigen::VectorXd& b() const { return b_; }
  const Eigen::VectorXd& c() const { return c_; }
  int nk() const { return nk_; }
  double sample_time_s() const { return sample_time_s_; }
  double noise_variance() const { return noise_variance_; }
  void set_noise_variance(double variance) { noise_variance_ = variance; }

  // y = B/A u(t-nk) + C/A e from rest (zero past); e may be empty for the noise-free response.
  Eigen::VectorXd simulate(const Eigen::VectorXd& u, const Eigen::VectorXd& e = {}) const;

  // Free-run (infinite-horizon) simulation against a measured record, as MATLAB `compare`: the
  // first startup_samples() outputs are taken from y_measured as initial conditions (the model
  // has no way to know the state before them), after which only u drives the model.
  Eigen::VectorXd simulate_from(const Eigen::VectorXd& u, const Eigen::VectorXd& y_measured) const;

  // One-step-ahead prediction errors eps(t) = y(t) - yhat(t|t-1), i.e. the ARX equation error
  // filtered by 1/C. Zero for t < startup_samples().
  Eigen::VectorXd prediction_errors(const Eigen::VectorXd& u, const Eigen::VectorXd& y) const;

  // k-step-ahead prediction yhat(t|t-k): measured y and innovations up to t-k, the model with
  // zero future noise for the remaining k steps. k = 1 is the one-step predictor; k larger than
  // the record is the same as simulate_from. Outputs before startup_samples() are copied from y.
  Eigen::VectorXd predict(const Eigen::VectorXd& u, const Eigen::VectorXd& y,
                          int horizon_samples) const;

  std::string to_string() const;

 private:
  Eigen::VectorXd a_ = Eigen::VectorXd::Ones(1);
  Eigen::VectorXd b_;
  Eigen::VectorXd c_ = Eigen::VectorXd::Ones(1);
  int nk_ = 0;
  double sample_time_s_ = 1.0;
  double noise_variance_ = 0.0;
};

}  // namespace testbed::sysid
