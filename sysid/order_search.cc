#include "sysid/order_search.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "sysid/validation.h"

namespace testbed::sysid {

OrderSearch::OrderSearch(OrderSearchOptions options) : options_(options) {
  if (options_.na_min > options_.na_max || options_.nb_min > options_.nb_max ||
      options_.nc_min > options_.nc_max || options_.nk_min > options_.nk_max) {
    throw std::invalid_argument("empty order range");
  }
}

std::vector<OrderSearchRow> OrderSearch::run(const IoData& estimation,
                                             const IoData& validation) const {
  std::vector<OrderSearchRow> rows;
  for (int na = options_.na_min; na <= options_.na_max; ++na) {
    for (int nb = options_.nb_min; nb <= options_.nb_max; ++nb) {
      for (int nc = options_.nc_min; nc <= options_.nc_max; ++nc) {
        for (int nk = options_.nk_min; nk <= options_.nk_max; ++nk) {
          OrderSearchRow row;
          row.orders = {na, nb, nc, nk};
          row.model = ArmaxEstimator(row.orders, options_.pem).fit(estimation);
          row.validation_fit_percent =
              model_fit_percent(row.model, validation, options_.validation_horizon_samples);
          // One N for every row: with each model's own count (N minus its startup samples) a
          // one-sample difference would shift AIC by log V, ~14 here.
          const double n = static_cast<double>(estimation.samples());
          const double d = row.orders.parameter_count();
          row.estimation_loss = row.model.noise_variance();
          row.aic = n * std::log(row.estimation_loss) + 2.0 * d;
          row.fpe = row.estimation_loss * (1.0 + d / n) / (1.0 - d / n);
          row.residuals_white =
              analyse_residuals(row.model, validation, options_.residual_max_lag).residuals_white;
          rows.push_back(std::move(row));
        }
      }
    }
  }
  double best_fit = -INFINITY, best_aic = INFINITY;
  for (const auto& row : rows) {
    if (std::isfinite(row.validation_fit_percent)) {
      best_fit = std::max(best_fit, row.validation_fit_percent);
    }
    if (std::isfinite(row.aic)) best_aic = std::min(best_aic, row.aic);
  }
  const bool any_white = std::any_of(rows.begin(), rows.end(),
                                     [](const OrderSearchRow& row) { return row.residuals_white; });
  const bool need_white = options_.require_white_residuals && any_white;
  for (auto& row : rows) {
    row.within_tolerance =
        row.validation_fit_percent >= best_fit - options_.fit_tolerance_percent &&
        row.aic <= best_aic + options_.aic_tolerance && (row.residuals_white || !need_white);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const OrderSearchRow& l, const OrderSearchRow& r) {
    if (l.within_tolerance != r.within_tolerance) return l.within_tolerance;
    if (l.within_tolerance) {
      if (l.orders.parameter_count() != r.orders.parameter_count()) {
        return l.orders.parameter_count() < r.orders.parameter_count();
      }
      return l.aic < r.aic;
    }
    // NaN (a diverging simulation) sorts last.
    if (std::isnan(l.validation_fit_percent)) return false;
    if (std::isnan(r.validation_fit_percent)) return true;
    return l.validation_fit_percent > r.validation_fit_percent;
  });
  return rows;
}

std::string OrderSearch::format_table(const std::vector<OrderSearchRow>& rows, int max_rows) {
  std::string text = fmt::format("{:>4} {:>13} {:>3} {:>10} {:>12} {:>11} {:>6} {:>4}\n", "rank",
                                 "[na nb nc nk]", "d", "val fit %", "AIC", "FPE", "white", "cand");
  const int count = std::min<int>(max_rows, static_cast<int>(rows.size()));
  for (int i = 0; i < count; ++i) {
    const auto& row = rows[i];
    text += fmt::format("{:>4} {:>13} {:>3} {:>10.4f} {:>12.1f} {:>11.4e} {:>6} {:>4}\n", i + 1,
                        row.orders.to_string(), row.orders.parameter_count(),
                        row.validation_fit_percent, row.aic, row.fpe,
                        row.residuals_white ? "yes" : "no", row.within_tolerance ? "yes" : "");
  }
  return text;
}

}  // namespace testbed::sysid
