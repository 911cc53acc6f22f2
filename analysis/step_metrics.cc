#include "analysis/step_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace testbed::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// First instant at index >= from where n crosses level upwards (interpolated); NaN if never.
double first_crossing(const std::vector<double>& t, const std::vector<double>& n, double level,
                      std::size_t from, std::size_t* index) {
  for (std::size_t i = from; i < n.size(); ++i) {
    if (n[i] >= level) {
      *index = i;
      if (i == from) return t[i];
      const double f = (level - n[i - 1]) / (n[i] - n[i - 1]);
      return t[i - 1] + f * (t[i] - t[i - 1]);
    }
  }
  *index = n.size();
  return kNaN;
}

double rise_time(const std::vector<double>& t, const std::vector<double>& n, double lo, double hi) {
  std::size_t i_lo = 0, i_hi = 0;
  const double t_lo = first_crossing(t, n, lo, 0, &i_lo);
  if (std::isnan(t_lo)) return kNaN;
  const double t_hi = first_crossing(t, n, hi, i_lo, &i_hi);
  return t_hi - t_lo;
}

double settling_time(const std::vector<double>& t, const std::vector<double>& err_abs, double band,
                     double t_step) {
  std::size_t last_out = err_abs.size();
  for (std::size_t i = err_abs.size(); i-- > 0;) {
    if (err_abs[i] > band) {
      last_out = i;
      break;
    }
  }
  if (last_out == err_abs.size()) return t.front() - t_step;  // always inside
  if (last_out + 1 >= err_abs.size()) return kNaN;            // still outside at the end
  return t[last_out + 1] - t_step;
}

}  // namespace

StepMetrics compute_step_metrics(const std::vector<double>& t_all, const std::vector<double>& y_all,
                                 double y0, double y_final, const StepMetricsOptions& options) {
  if (t_all.size() != y_all.size() || t_all.size() < 2) {
    throw std::invalid_argument("compute_step_metrics: t and y must have the same size >= 2");
  }
  if (y_final == y0 || !std::isfinite(y_final) || !std::isfinite(y0)) {
    throw std::invalid_argument("compute_step_metrics: need finite y0 != y_final");
  }
  if (options.smoothing_window < 1 || options.smoothing_window % 2 == 0) {
    throw std::invalid_argument("compute_step_metrics: smoothing_window must be odd and >= 1");
  }
  if (!(options.tail_fraction > 0 && options.tail_fraction <= 1) || !(options.noise_band >= 0)) {
    throw std::invalid_argument("compute_step_metrics: tail_fraction in (0, 1], noise_band >= 0");
  }
  std::vector<double> t, y_raw;
  for (std::size_t i = 0; i < t_all.size(); ++i) {
    if (t_all[i] >= options.t_step_s) {
      t.push_back(t_all[i]);
      y_raw.push_back(y_all[i]);
    }
  }
  if (t.size() < 2) throw std::invalid_argument("compute_step_metrics: < 2 samples after step");

  // Centred moving average (the window shrinks symmetrically at the ends).
  const int half = options.smoothing_window / 2;
  const int count = static_cast<int>(y_raw.size());
  std::vector<double> y(y_raw.size());
  for (int i = 0; i < count; ++i) {
    const int h = std::min({half, i, count - 1 - i});
    double sum = 0.0;
    for (int j = i - h; j <= i + h; ++j) sum += y_raw[j];
    y[i] = sum / (2 * h + 1);
  }

  const double S = y_final - y0;
  std::vector<double> n(y.size()), err_abs(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    n[i] = (y[i] - y0) / S;
    err_abs[i] = std::abs(y[i] - y_final);
  }

  StepMetrics m;
  m.rise_time_10_90_s = rise_time(t, n, 0.1, 0.9);
  m.rise_time_5_95_s = rise_time(t, n, 0.05, 0.95);
  const auto max_it = std::max_element(n.begin(), n.end());
  const auto min_it = std::min_element(n.begin(), n.end());
  m.overshoot_percent = 100.0 * std::max(0.0, *max_it - 1.0);
  m.undershoot_percent = 100.0 * std::max(0.0, -*min_it);
  const std::size_t ip = static_cast<std::size_t>(max_it - n.begin());
  m.peak = y[ip];
  m.peak_time_s = t[ip] - options.t_step_s;
  m.settling_time_5_s =
      settling_time(t, err_abs, 0.05 * std::abs(S) + options.noise_band, options.t_step_s);
  m.settling_time_2_s =
      settling_time(t, err_abs, 0.02 * std::abs(S) + options.noise_band, options.t_step_s);
  const std::size_t tail =
      std::max<std::size_t>(1, static_cast<std::size_t>(options.tail_fraction * y_raw.size()));
  double sum = 0.0;
  for (std::size_t i = y_raw.size() - tail; i < y_raw.size(); ++i) sum += y_raw[i];
  m.steady_state_value = sum / static_cast<double>(tail);
  m.steady_state_error = y_final - m.steady_state_value;
  return m;
}

}  // namespace testbed::analysis
