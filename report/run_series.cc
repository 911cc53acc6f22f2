#include "report/run_series.h"

#include <cmath>

namespace testbed::report {
namespace {

std::optional<std::vector<double>> error_mm(const CsvTable& log, int axes) {
  static const char* kTip[] = {"tip_x_m", "tip_y_m", "tip_z_m"};
  static const char* kRef[] = {"tip_ref_x_m", "tip_ref_y_m", "tip_ref_z_m"};
  const std::vector<double>* tip[3];
  const std::vector<double>* ref[3];
  for (int a = 0; a < axes; ++a) {
    tip[a] = log.find(kTip[a]);
    ref[a] = log.find(kRef[a]);
    if (!tip[a] || !ref[a]) return std::nullopt;
  }
  std::vector<double> out(log.rows());
  for (size_t i = 0; i < out.size(); ++i) {
    double sum = 0;
    for (int a = 0; a < axes; ++a) {
      const double d = (*tip[a])[i] - (*ref[a])[i];
      sum += d * d;
    }
    out[i] = 1000.0 * std::sqrt(sum);  // NaN cells stay NaN: a gap in the plot
  }
  return out;
}

}  // namespace

std::optional<std::vector<double>> tip_error_mm(const CsvTable& log) { return error_mm(log, 3); }

std::optional<std::vector<double>> tip_plane_error_mm(const CsvTable& log) {
  return error_mm(log, 2);
}

std::optional<std::vector<double>> scaled_column(const CsvTable& table, const char* column,
                                                 double factor) {
  const std::vector<double>* values = table.find(column);
  if (!values) return std::nullopt;
  std::vector<double> out(*values);
  for (double& v : out) v *= factor;
  return out;
}

}  // namespace testbed::report
