#include "tasks/force_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace testbed::tasks {

namespace {

std::vector<double> slice(const std::vector<double>& v, size_t begin, size_t end) {
  return {v.begin() + static_cast<std::ptrdiff_t>(begin),
          v.begin() + static_cast<std::ptrdiff_t>(end)};
}

double mean_of_finite_tail(const std::vector<double>& v, double fraction) {
  const size_t begin = v.size() - static_cast<size_t>(std::ceil(fraction * v.size()));
  double sum = 0.0;
  long n = 0;
  for (size_t i = begin; i < v.size(); ++i) {
    if (std::isfinite(v[i])) {
      sum += v[i];
      ++n;
    }
  }
  return n ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

double tail_std(const std::vector<double>& v, double fraction) {
  const size_t n = std::max<size_t>(2, static_cast<size_t>(std::ceil(fraction * v.size())));
  const size_t begin = v.size() - std::min(n, v.size());
  double mean = 0.0;
  for (size_t i = begin; i < v.size(); ++i) mean += v[i];
  mean /= static_cast<double>(v.size() - begin);
  double sq = 0.0;
  for (size_t i = begin; i < v.size(); ++i) sq += (v[i] - mean) * (v[i] - mean);
  return std::sqrt(sq / static_cast<double>(v.size() - begin - 1));
}

}  // namespace

ForceRunSummary summarise_force_run(const ForceTrace& trace, const std::vector<ForceStep>& steps,
                                    double noise_band_N) {
  ForceRunSummary out;
  const std::vector<double>& t = trace.t_s;
  const bool has_true = !trace.true_N.empty() && std::isfinite(trace.true_N.front());
  for (size_t i = 0; i < steps.size(); ++i) {
    const double t_begin = steps[i].t_s;
    const double t_end =
        i + 1 < steps.size() ? steps[i + 1].t_s : std::numeric_limits<double>::infinity();
    size_t a = 0;
    while (a < t.size() && t[a] + 1e-9 < t_begin) ++a;
    size_t b = a;
    while (b < t.size() && t[b] + 1e-9 < t_end) ++b;
    if (b < a + 8) break;  // the record ends before this step has a response worth measuring
    ForceStepResult r;
    r.step = steps[i];
    r.samples = static_cast<double>(b - a);
    const std::vector<double> ts = slice(t, a, b);
    analysis::StepMetricsOptions measured_options;
    measured_options.t_step_s = t_begin;
    measured_options.smoothing_window = 5;
    measured_options.noise_band = noise_band_N;
    const std::vector<double> measured = slice(trace.measured_N, a, b);
    r.on_measured = analysis::compute_step_metrics(ts, measured, steps[i].from_N, steps[i].to_N,
                                                   measured_options);
    for (double f : measured) r.peak_measured_N = std::max(r.peak_measured_N, f);
    if (has_true) {
      const std::vector<double> truth = slice(trace.true_N, a, b);
      analysis::StepMetricsOptions true_options;
      true_options.t_step_s = t_begin;
      // The sensor noise fed back through the loop moves the true force too: the band is
      // widened by 3 sigma of that floor, measured over the last 30 % of the window.
      r.noise_floor_N = tail_std(truth, 0.3);
      // Capped at 2 % of the step: a larger "floor" is an oscillation, not noise, and must not
      // widen the band (at most to 4 % for the 2 % settling time).
      true_options.noise_band =
          std::min(3.0 * r.noise_floor_N, 0.02 * std::abs(steps[i].to_N - steps[i].from_N));
      r.on_true =
          analysis::compute_step_metrics(ts, truth, steps[i].from_N, steps[i].to_N, true_options);
      r.has_true = true;
      r.peak_true_N = truth.front();
      for (double f : truth) r.peak_true_N = std::max(r.peak_true_N, f);
    }
    out.steps.push_back(r);
  }
  if (!trace.stiffness_estimate_N_m.empty() && std::isfinite(trace.stiffness_estimate_N_m.back())) {
    out.has_rls = true;
    out.stiffness_estimate_N_m = mean_of_finite_tail(trace.stiffness_estimate_N_m, 0.2);
    out.damping_estimate_N_s_m = mean_of_finite_tail(trace.damping_estimate_N_s_m, 0.2);
  }
  if (has_true) {
    double sum = 0.0;
    for (size_t k = 0; k < t.size(); ++k) {
      const double e = trace.reference_N[k] - trace.true_N[k];
      sum += e * e;
    }
    out.rms_error_true_N = t.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(t.size()));
  }
  return out;
}

}  // namespace testbed::tasks
