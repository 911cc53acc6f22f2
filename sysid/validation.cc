#include "sysid/validation.h"

#include <cmath>
#include <stdexcept>

namespace testbed::sysid {
namespace {

constexpr double kNormalQuantile99TwoSided = 2.58;
constexpr double kNormalQuantile99OneSided = 2.326;

// Normalised cross-covariance sum_t a(t) b(t - lag) / sqrt(sum a^2 sum b^2).
double normalised_correlation(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int lag) {
  const Eigen::Index n = a.size();
  const double scale = std::sqrt(a.squaredNorm() * b.squaredNorm());
  if (scale == 0.0) return 0.0;
  return a.tail(n - lag).dot(b.head(n - lag)) / scale;
}

// Smallest k with P(Binomial(m, p) > k) < 1 - level.
int binomial_allowance(int m, double p, double level) {
  double cumulative = 0.0, term = std::pow(1.0 - p, m);
  for (int k = 0; k <= m; ++k) {
    cumulative += term;
    if (cumulative >= level) return k;
    term *= static_cast<double>(m - k) / static_cast<double>(k + 1) * p / (1.0 - p);
  }
  return m;
}

// Wilson-Hilferty approximation of the chi-square quantile (good to < 1 % for m >= 5).
double chi_square_quantile(int degrees_of_freedom, double z) {
  const double m = degrees_of_freedom;
  const double h = 2.0 / (9.0 * m);
  return m * std::pow(1.0 - h + z * std::sqrt(h), 3);
}

}  // namespace

double fit_percent(const Eigen::VectorXd& y_measured, const Eigen::VectorXd& y_model,
                   int skip_samples) {
  if (y_measured.size() != y_model.size()) throw std::invalid_argument("lengths differ");
  const Eigen::Index n = y_measured.size() - skip_samples;
  if (n < 2) throw std::invalid_argument("too few samples for a fit");
  const Eigen::VectorXd y = y_measured.tail(n);
  const double spread = (y.array() - y.mean()).matrix().norm();
  return 100.0 * (1.0 - (y - y_model.tail(n)).norm() / spread);
}

double model_fit_percent(const PolynomialModel& model, const IoData& data, int horizon_samples) {
  const Eigen::VectorXd y_model = horizon_samples <= 0
                                      ? model.simulate_from(data.u, data.y)
                                      : model.predict(data.u, data.y, horizon_samples);
  return fit_percent(data.y, y_model, model.orders().startup_samples());
}

ResidualAnalysis analyse_residuals(const PolynomialModel& model, const IoData& data, int max_lag) {
  const int start = model.orders().startup_samples();
  const Eigen::VectorXd all_eps = model.prediction_errors(data.u, data.y);
  const Eigen::Index n = all_eps.size() - start;
  if (max_lag < 1 || max_lag >= n) throw std::invalid_argument("bad max_lag");
  Eigen::VectorXd eps = all_eps.tail(n);
  eps.array() -= eps.mean();
  Eigen::VectorXd u = data.u.tail(n);
  u.array() -= u.mean();

  ResidualAnalysis result;
  result.samples = static_cast<int>(n);
  result.max_lag = max_lag;
  result.residual_autocorrelation.resize(max_lag + 1);
  result.input_residual_crosscorrelation.resize(max_lag + 1);
  result.confidence_bound = kNormalQuantile99TwoSided / std::sqrt(static_cast<double>(n));
  for (int lag = 0; lag <= max_lag; ++lag) {
    const double r_ee = normalised_correlation(eps, eps, lag);
    const double r_eu = normalised_correlation(eps, u, lag);
    result.residual_autocorrelation(lag) = r_ee;
    result.input_residual_crosscorrelation(lag) = r_eu;
    if (lag > 0 && std::abs(r_ee) > result.confidence_bound) ++result.autocorrelation_exceedances;
    if (std::abs(r_eu) > result.confidence_bound) ++result.crosscorrelation_exceedances;
    if (lag > 0) {
      result.portmanteau_statistic += static_cast<double>(n) * (static_cast<double>(n) + 2.0) *
                                      r_ee * r_ee / static_cast<double>(n - lag);
    }
  }
  result.allowed_exceedances = binomial_allowance(max_lag + 1, 0.01, 0.99);
  result.portmanteau_threshold = chi_square_quantile(max_lag, kNormalQuantile99OneSided);
  result.residuals_white = result.autocorrelation_exceedances <= result.allowed_exceedances &&
                           result.portmanteau_statistic < result.portmanteau_threshold;
  result.residuals_uncorrelated_with_input =
      result.crosscorrelation_exceedances <= result.allowed_exceedances;
  return result;
}

}  // namespace testbed::sysid
