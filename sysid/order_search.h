#pragma once
// Order search over ARMAX structures, the loop of the thesis's script (appendix A.1): every
// [na nb nc nk] in the ranges is estimated on the estimation record and scored on the
// validation record. The thesis kept the highest validation fit; with noise the largest models
// always win that by a hair, so here the selected model is the one with the fewest parameters
// among those whose validation fit is within fit_tolerance_percent of the best (ties broken by
// AIC on the estimation data).
#include <string>
#include <vector>

#include "sysid/armax.h"
#include "sysid/io_data.h"
#include "sysid/polynomial_model.h"

namespace testbed::sysid {

struct OrderSearchOptions {
  int na_min = 2, na_max = 5;
  int nb_min = 1, nb_max = 3;
  int nc_min = 0, nc_max = 2;
  int nk_min = 0, nk_max = 2;
  double fit_tolerance_percent = 0.1;
  // 0: validation fit of the free-run simulation (as MATLAB `compare` by default, the thesis's
  // choice); k > 0: fit of the k-step-ahead prediction.
  int validation_horizon_samples = 0;
  ArmaxEstimatorOptions pem;
};

struct OrderSearchRow {
  ModelOrders orders;
  PolynomialModel model;
  double validation_fit_percent = 0.0;
  double estimation_loss = 0.0;  // V, mean squared one-step prediction error
  double aic = 0.0;              // N log V + 2 d on the estimation data
  double fpe = 0.0;              // V (1 + d/N) / (1 - d/N)
  bool within_tolerance = false;  // validation fit within the tolerance of the best
};

class OrderSearch {
 public:
  explicit OrderSearch(OrderSearchOptions options = {});

  // Ranked best first: the rows within tolerance by (parameter count, AIC), then the rest by
  // validation fit. Both records should be detrended (IoData::without_means).
  std::vector<OrderSearchRow> run(const IoData& estimation, const IoData& validation) const;

  // Fixed-width text table of the ranked rows (the first max_rows).
  static std::string format_table(const std::vector<OrderSearchRow>& rows, int max_rows);

 private:
  OrderSearchOptions options_;
};

}  // namespace testbed::sysid
