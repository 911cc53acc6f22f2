#pragma once
// Model validation on a separate data set, the two checks of thesis section 2.6.2: the fit of
// the model's output to measured data, and residual analysis (the residuals of a good model are
// white and uncorrelated with past inputs).
#include <Eigen/Core>

#include "sysid/io_data.h"
#include "sysid/polynomial_model.h"

namespace testbed::sysid {

// 100 (1 - ||y - y_model|| / ||y - mean(y)||), MATLAB `compare`'s normalised-RMSE fit, over
// samples [skip_samples, N). 100 is a perfect fit; it can be negative.
double fit_percent(const Eigen::VectorXd& y_measured, const Eigen::VectorXd& y_model,
                   int skip_samples = 0);

// Free-run simulation fit (horizon_samples <= 0) or k-step-ahead prediction fit of a model on
// a record; the initial-condition samples are excluded.
double model_fit_percent(const PolynomialModel& model, const IoData& data, int horizon_samples = 0);

struct ResidualAnalysis {
  int samples = 0;                                  // N, residuals used
  int max_lag = 0;                                  // M
  Eigen::VectorXd residual_autocorrelation;         // r_ee(tau), tau = 0..M, r_ee(0) = 1
  Eigen::VectorXd input_residual_crosscorrelation;  // r_eu(tau) = E e(t) u(t - tau), 0..M
  double confidence_bound = 0.0;         // 2.58 / sqrt(N): 99 % band for a white sequence
  int autocorrelation_exceedances = 0;   // lags 1..M outside the band
  int crosscorrelation_exceedances = 0;  // lags 0..M outside the band
  // Most exceedances a white sequence shows with probability >= 99 % (binomial, p = 0.01):
  // with 25 lags, 2.6 % of white sequences have 2 or more lags outside a 99 % band, so demanding
  // zero would reject good models one time in five.
  int allowed_exceedances = 0;
  double portmanteau_statistic = 0.0;  // Ljung-Box Q over lags 1..M, ~ chi2(M) if white
  double portmanteau_threshold = 0.0;  // chi2(M) 99 % quantile
  bool residuals_white = false;        // both the band count and the portmanteau test pass
  bool residuals_uncorrelated_with_input = false;
  bool passes() const { return residuals_white && residuals_uncorrelated_with_input; }
};

// One-step prediction residuals of the model on the data, analysed for lags 0..max_lag.
ResidualAnalysis analyse_residuals(const PolynomialModel& model, const IoData& data,
                                   int max_lag = 25);

}  // namespace testbed::sysid
