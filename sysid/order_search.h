#pragma once
// Order search over ARMAX structures, the loop of the thesis's script (appendix A.1): every
// [na nb nc nk] in the ranges is estimated on the estimation record and scored on the
// validation record.
//
// The thesis kept the highest free-run validation fit. On the force loop (a pole at 1.00048)
// that fit is dominated by the integrated noise of the validation record, not by model error:
// on a test record the true [3 2 0 2] scored 97.4 % while a wrong [2 1 2 2] scored 99.1 %. So the
// fit is only a gate here, and the choice is made by parsimony on AIC. A model is a candidate
// when all of these hold:
//   - its AIC on the estimation data is within aic_tolerance of the lowest AIC;
//   - its validation fit is within fit_tolerance_percent of the best validation fit;
//   - its one-step residuals on the validation data are white (dropped if no model's are).
// The selected model is the candidate with the fewest parameters (ties: lowest AIC).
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
  double fit_tolerance_percent = 5.0;
  // Over-fitted models lower N log V by ~1 per extra parameter and pay 2, so the true order sits
  // within a few units of the minimum; under-fitted ones are hundreds to thousands above.
  double aic_tolerance = 10.0;
  bool require_white_residuals = true;
  int residual_max_lag = 25;
  // 0: validation fit of the free-run simulation (as MATLAB `compare` by default, the thesis's
  // choice); k > 0: fit of the k-step-ahead prediction.
  int validation_horizon_samples = 0;
  ArmaxEstimatorOptions pem;
};

struct OrderSearchRow {
  ModelOrders orders;
  PolynomialModel model;
  double validation_fit_percent = 0.0;
  double estimation_loss = 0.0;   // V, mean squared one-step prediction error
  double aic = 0.0;               // N log V + 2 d on the estimation data
  double fpe = 0.0;               // V (1 + d/N) / (1 - d/N)
  bool residuals_white = false;   // one-step residuals on the validation data
  bool within_tolerance = false;  // a candidate: AIC, fit and whiteness gates all passed
};

class OrderSearch {
 public:
  explicit OrderSearch(OrderSearchOptions options = {});

  // Ranked best first: the candidates within tolerance by (parameter count, AIC), then the rest
  // by validation fit. Both records should be detrended (IoData::without_means).
  std::vector<OrderSearchRow> run(const IoData& estimation, const IoData& validation) const;

  // Fixed-width text table of the ranked rows (the first max_rows).
  static std::string format_table(const std::vector<OrderSearchRow>& rows, int max_rows);

 private:
  OrderSearchOptions options_;
};

}  // namespace testbed::sysid
