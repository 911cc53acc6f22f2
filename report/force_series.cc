#include "report/force_series.h"

#include <cmath>

#include "report/chart_frame.h"

namespace testbed::report {
namespace {

template <typename Keep>
std::vector<size_t> rows_where(const CsvTable& log, Keep keep) {
  const std::vector<double>* phase = log.find("phase");
  std::vector<size_t> rows;
  for (size_t i = 0; i < log.rows(); ++i) {
    if (!phase || keep((*phase)[i])) rows.push_back(i);
  }
  return rows;
}

}  // namespace

bool is_force_log(const CsvTable& log) { return log.has("force_ref_N"); }

std::vector<size_t> rows_from_phase(const CsvTable& log, ForcePhase first) {
  // NaN phases compare false: rows with an unreadable phase are left out.
  return rows_where(log, [&](double p) { return p >= static_cast<int>(first); });
}

std::vector<size_t> rows_in_phase(const CsvTable& log, ForcePhase phase) {
  return rows_where(log, [&](double p) { return p == static_cast<int>(phase); });
}

std::vector<double> pick_rows(const std::vector<double>& values, const std::vector<size_t>& rows) {
  std::vector<double> out;
  out.reserve(rows.size());
  for (const size_t i : rows) out.push_back(values[i]);
  return out;
}

bool any_finite(const std::vector<double>& values) {
  for (const double v : values) {
    if (std::isfinite(v)) return true;
  }
  return false;
}

std::optional<double> control_start_s(const RunData& run) {
  if (const auto t0 = metric_number(run.flat, "force_control.t_control_start_s")) return t0;
  if (!run.log || !run.log->has("t_s") || !run.log->has("phase")) return std::nullopt;
  const std::vector<size_t> rows = rows_in_phase(*run.log, ForcePhase::kForceControl);
  if (rows.empty()) return std::nullopt;
  return run.log->column("t_s")[rows.front()];
}

Series level_line(const std::string& label, const Series& over, double value, int colour) {
  Range x;
  for (size_t i = 0; i < over.x.size() && i < over.y.size(); ++i) {
    if (std::isfinite(over.y[i])) x.add(over.x[i]);
  }
  return {label, {x.lo, x.hi}, {value, value}, Series::Style::kDashed, colour};
}

}  // namespace testbed::report
