#include "sysid/closed_loop_identification.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace testbed::sysid {
namespace {

bool has_family(const IdentificationOptions& options, ModelFamily family) {
  return std::find(options.families.begin(), options.families.end(), family) !=
         options.families.end();
}

void check_options(const IdentificationOptions& options) {
  if (!(options.estimation_fraction > 0.0 && options.estimation_fraction < 1.0)) {
    throw std::invalid_argument(
        fmt::format("identify_force_loop: estimation_fraction must be in (0, 1), got {}",
                    options.estimation_fraction));
  }
  if (options.families.empty()) {
    throw std::invalid_argument("identify_force_loop: no model family requested");
  }
  for (auto it = options.families.begin(); it != options.families.end(); ++it) {
    if (std::find(std::next(it), options.families.end(), *it) != options.families.end()) {
      throw std::invalid_argument(
          fmt::format("identify_force_loop: family {} requested twice", to_string(*it)));
    }
  }
  if (has_family(options, ModelFamily::kArmax) && options.search.nc_max < 1) {
    throw std::invalid_argument(fmt::format(
        "identify_force_loop: the ARMAX family needs nc_max >= 1, got {}", options.search.nc_max));
  }
  if (options.ranking_rows < 1) {
    throw std::invalid_argument("identify_force_loop: ranking_rows must be >= 1");
  }
}

void check_record(const Eigen::VectorXd& u, const Eigen::VectorXd& y, double ts_s) {
  if (!(std::isfinite(ts_s) && ts_s > 0.0)) {
    throw std::invalid_argument(fmt::format(
        "identify_force_loop: sample time must be positive and finite, got {} s", ts_s));
  }
  if (u.size() != y.size()) {
    throw std::invalid_argument(
        fmt::format("identify_force_loop: u has {} samples but y has {}", u.size(), y.size()));
  }
  for (Eigen::Index t = 0; t < u.size(); ++t) {
    if (!std::isfinite(u(t)) || !std::isfinite(y(t))) {
      throw std::invalid_argument(fmt::format(
          "identify_force_loop: non-finite sample at index {} (u {}, y {})", t, u(t), y(t)));
    }
  }
}

bool is_constant(const Eigen::VectorXd& v) { return v.maxCoeff() == v.minCoeff(); }

// The family's share of the order grid: ARX is the nc = 0 slice, ARMAX the nc >= 1 rest.
OrderSearchOptions family_search(const OrderSearchOptions& search, ModelFamily family) {
  OrderSearchOptions out = search;
  if (family == ModelFamily::kArx) {
    out.nc_min = out.nc_max = 0;
  } else {
    out.nc_min = std::max(1, search.nc_min);
  }
  return out;
}

FamilyIdentification identify_family(ModelFamily family, const IoData& estimation,
                                     const IoData& validation,
                                     const IdentificationOptions& options) {
  const OrderSearchOptions search = family_search(options.search, family);
  std::vector<OrderSearchRow> rows = OrderSearch(search).run(estimation, validation);
  FamilyIdentification result;
  result.family = family;
  result.structures_searched = static_cast<int>(rows.size());
  result.model = rows.front().model;
  result.estimation_fit = {model_fit_percent(result.model, estimation, 0),
                           model_fit_percent(result.model, estimation, 1)};
  result.validation_fit = {model_fit_percent(result.model, validation, 0),
                           model_fit_percent(result.model, validation, 1)};
  result.validation_residuals =
      analyse_residuals(result.model, validation, search.residual_max_lag);
  rows.resize(std::min<size_t>(rows.size(), static_cast<size_t>(options.ranking_rows)));
  result.ranking = std::move(rows);
  return result;
}

// True when l is the better family model: residual tests passed first, then the free-run
// validation fit, a NaN fit (a diverging free run) being the worst.
bool better_family(const FamilyIdentification& l, const FamilyIdentification& r) {
  if (l.validation_residuals.passes() != r.validation_residuals.passes()) {
    return l.validation_residuals.passes();
  }
  const double l_fit = l.validation_fit.simulation_percent;
  const double r_fit = r.validation_fit.simulation_percent;
  if (std::isnan(r_fit)) return !std::isnan(l_fit);
  return l_fit > r_fit;
}

int best_family_index(const std::vector<FamilyIdentification>& families) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(families.size()); ++i) {
    if (better_family(families[i], families[best])) best = i;
  }
  return best;
}

}  // namespace

const char* to_string(ModelFamily family) { return family == ModelFamily::kArx ? "ARX" : "ARMAX"; }

const char* to_string(MeanRemoval removal) {
  switch (removal) {
    case MeanRemoval::kNone:
      return "none";
    case MeanRemoval::kOutput:
      return "output";
    case MeanRemoval::kInputAndOutput:
      return "input_and_output";
  }
  return "unknown";
}

int minimum_samples_per_part(const IdentificationOptions& options) {
  const OrderSearchOptions& s = options.search;
  int lags = std::max(s.na_max, s.nb_max + s.nk_max);
  int unknowns = s.na_max + s.nb_max;
  if (has_family(options, ModelFamily::kArmax)) {
    const int largest = s.na_max + s.nb_max + s.nc_max;
    const int long_arx =
        s.pem.high_order_arx > 0 ? s.pem.high_order_arx : std::max(20, 2 * largest);
    lags = std::max({lags, s.nc_max, long_arx + s.nk_max});
    unknowns = std::max(unknowns, 2 * long_arx);
  }
  return lags + std::max(2 * unknowns, 2 * s.residual_max_lag);
}

IdentificationReport identify_force_loop(const Eigen::VectorXd& u, const Eigen::VectorXd& y,
                                         double ts_s, const IdentificationOptions& options) {
  check_options(options);
  check_record(u, y, ts_s);
  const int samples = static_cast<int>(y.size());
  const int estimation_samples =
      static_cast<int>(std::lround(options.estimation_fraction * static_cast<double>(samples)));
  const int validation_samples = samples - estimation_samples;
  const int needed = minimum_samples_per_part(options);
  if (std::min(estimation_samples, validation_samples) < needed) {
    throw std::invalid_argument(fmt::format(
        "identify_force_loop: {} samples split {} / {} (estimation / validation); each part "
        "needs at least {} for these orders",
        samples, estimation_samples, validation_samples, needed));
  }
  const Eigen::VectorXd u_est = u.head(estimation_samples);
  const Eigen::VectorXd y_est = y.head(estimation_samples);
  if (is_constant(u_est)) {
    throw std::invalid_argument(
        "identify_force_loop: u is constant on the estimation part (no "
        "excitation)");
  }
  if (is_constant(y_est) || is_constant(y.tail(validation_samples))) {
    throw std::invalid_argument(
        "identify_force_loop: y is constant on the estimation or validation part");
  }

  IdentificationReport report;
  report.sample_time_s = ts_s;
  report.estimation_samples = estimation_samples;
  report.validation_samples = validation_samples;
  report.mean_removal = options.mean_removal;
  if (options.mean_removal == MeanRemoval::kInputAndOutput) report.input_offset = u_est.mean();
  if (options.mean_removal != MeanRemoval::kNone) report.output_offset_n = y_est.mean();

  IoData estimation{u_est, y_est, ts_s};
  estimation.u.array() -= report.input_offset;
  estimation.y.array() -= report.output_offset_n;
  const IoData validation = validation_record(report, u, y);
  for (ModelFamily family : options.families) {
    report.families.push_back(identify_family(family, estimation, validation, options));
  }
  report.best_family = best_family_index(report.families);
  return report;
}

IoData validation_record(const IdentificationReport& report, const Eigen::VectorXd& u,
                         const Eigen::VectorXd& y) {
  if (u.size() != y.size() || y.size() != report.estimation_samples + report.validation_samples) {
    throw std::invalid_argument("validation_record: u and y are not the report's record");
  }
  IoData validation{u.tail(report.validation_samples), y.tail(report.validation_samples),
                    report.sample_time_s};
  validation.u.array() -= report.input_offset;
  validation.y.array() -= report.output_offset_n;
  return validation;
}

}  // namespace testbed::sysid
