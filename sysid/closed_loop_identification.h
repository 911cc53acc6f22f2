#pragma once
// Direct closed-loop identification of the force loop (thesis sections 2.6.2, 3.2, 4.3.5): from
// one record of the controller's velocity output u and the measured force y, sampled at ts_s,
// estimate ARX and ARMAX models over an order grid on the first part of the record, score them
// on the rest, and check the chosen ones by residual analysis on that held-out part.
//
//   argument   units         meaning
//   u          as recorded   the controller's velocity command (the plant input)
//   y          N             measured contact force (the plant output)
//   ts_s       s             sample time (0.02 in the thesis)
//   returns                  IdentificationReport; every fit in percent
//
// Each family is an OrderSearch (sysid/order_search.h) restricted to its C degree: ARX is
// nc = 0 (least squares), ARMAX is nc >= 1 (prediction error). The family's model is the
// search's first-ranked row: among the structures whose free-run validation fit is within
// fit_tolerance_percent of the best, whose AIC is near the lowest and whose residuals are white,
// the one with the fewest parameters. The bare highest validation fit is not used because on this
// near-integrating loop it is decided by integrated noise (see order_search.h).
//
// The families are then compared the way the thesis validated its best-fitting models: a model
// that passes the residual tests beats one that does not, and the free-run validation fit decides
// between equals. Fit alone cannot tell the noise models apart: on force-loop data with
// C = 1 - 0.7 z^-1, ARX [3 2 0 2] (biased, coloured residuals) and ARMAX [3 2 1 2] (white) were
// within 0.5 points of free-run fit, each ahead on about half of the seeds tried.
//
// Computation only: no clock, no files. The caller times the search and writes the outputs
// (report/identification_plots.h).
#include <vector>

#include <Eigen/Core>

#include "sysid/io_data.h"
#include "sysid/order_search.h"
#include "sysid/polynomial_model.h"
#include "sysid/validation.h"

namespace testbed::sysid {

enum class ModelFamily { kArx, kArmax };
const char* to_string(ModelFamily family);  // "ARX", "ARMAX"

// Which means are subtracted before estimation. The means are those of the estimation part and
// are subtracted from both parts, so the validation data sees the same affine map as the model.
enum class MeanRemoval { kNone, kOutput, kInputAndOutput };
const char* to_string(MeanRemoval removal);  // "none", "output", "input_and_output"

struct IdentificationOptions {
  // First fraction of the record for estimation, the rest (contiguous) for validation.
  double estimation_fraction = 0.6;
  // Default kNone: both signals have a physical zero (u: the robot at rest; y: the sensor offset
  // is removed when the controller starts, thesis section 4.3.3), so their levels carry
  // information. A constant c subtracted from y enters every equation as A(1) c, zero only for
  // an exact integrator: at the thesis model's A(1) = -2e-4 and a 4 N mean (force held between
  // 2 and 6 N) that is 8e-4 N per sample, as large as the noise, and on such closed-loop data
  // the ARX search then picked [4 1 0 0] with coloured residuals instead of [3 2 0 2]. Removing
  // u's mean is no better for an integrator: that mean is the record's net motion, and
  // subtracting it adds a constant velocity the model integrates into a ramp. kOutput suits a
  // sensor whose offset was not removed; the thesis's detrend(z, 0) is kInputAndOutput.
  MeanRemoval mean_removal = MeanRemoval::kNone;
  std::vector<ModelFamily> families = {ModelFamily::kArx, ModelFamily::kArmax};
  // Order ranges (thesis appendix A.1: na 2..5, nb 1..3, nc 0..2, nk 0..2), the candidate gates,
  // the residual lags (25) and the PEM settings. The nc range is split between the families.
  OrderSearchOptions search;
  int ranking_rows = 10;  // rows of each family's ranking kept in the report
};

// Fit of a model's output to a record, percent (validation.h's fit_percent).
struct ModelFit {
  double simulation_percent = 0.0;  // free run from the record's initial samples
  double one_step_percent = 0.0;    // one-step-ahead prediction
};

struct FamilyIdentification {
  ModelFamily family = ModelFamily::kArx;
  PolynomialModel model;  // the chosen structure; orders() gives [na nb nc nk]
  ModelFit estimation_fit;
  ModelFit validation_fit;
  // One-step residuals on the validation part: r_ee and r_eu for lags 0..search.residual_max_lag
  // with the 99 % band; passes() is the thesis's residual test.
  ResidualAnalysis validation_residuals;
  int structures_searched = 0;
  std::vector<OrderSearchRow> ranking;  // best first, at most ranking_rows
};

struct IdentificationReport {
  double sample_time_s = 0.0;
  int estimation_samples = 0;  // record samples [0, estimation_samples) estimate
  int validation_samples = 0;  // the remaining ones validate
  MeanRemoval mean_removal = MeanRemoval::kNone;
  double input_offset = 0.0;     // subtracted from u before estimation (0 unless removed)
  double output_offset_n = 0.0;  // subtracted from y before estimation
  std::vector<FamilyIdentification> families;  // in the order of options.families
  // Index into families of the model to use: residual tests passed first, then the higher
  // free-run validation fit.
  int best_family = 0;
};

// Throws std::invalid_argument when u and y differ in length, hold non-finite values, are too
// short (minimum_samples_per_part on either part), are constant on a part (no excitation, or no
// output spread to fit), when ts_s is not a positive finite number, or when the options are
// inconsistent (fraction outside (0, 1), no or repeated family, empty order range, ARMAX with
// nc_max < 1).
IdentificationReport identify_force_loop(const Eigen::VectorXd& u, const Eigen::VectorXd& y,
                                         double ts_s, const IdentificationOptions& options = {});

// Fewest samples each part needs: the largest least-squares problem of the search (the ARMAX
// start's long ARX, 40 unknowns with the defaults) gets twice as many equations as unknowns,
// and the residual analysis twice as many samples as lags. 102 with the default options.
int minimum_samples_per_part(const IdentificationOptions& options);

// The validation part of the record as the models saw it (offsets subtracted), for plotting
// against a report made from the same u and y.
IoData validation_record(const IdentificationReport& report, const Eigen::VectorXd& u,
                         const Eigen::VectorXd& y);

}  // namespace testbed::sysid
