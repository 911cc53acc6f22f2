#include "report/identification_plots.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "report/html_page.h"
#include "report/line_chart.h"
#include "report/plot_canvas.h"

namespace testbed::report {
namespace {

using sysid::FamilyIdentification;
using sysid::IdentificationReport;

std::vector<double> to_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

nlohmann::json orders_json(const sysid::ModelOrders& orders) {
  return {{"na", orders.na}, {"nb", orders.nb}, {"nc", orders.nc}, {"nk", orders.nk}};
}

nlohmann::json fit_json(const sysid::ModelFit& fit) {
  return {{"simulation_percent", fit.simulation_percent},
          {"one_step_percent", fit.one_step_percent}};
}

nlohmann::json residuals_json(const sysid::ResidualAnalysis& r) {
  return {{"samples", r.samples},
          {"max_lag", r.max_lag},
          {"confidence_bound", r.confidence_bound},
          {"autocorrelation", to_vector(r.residual_autocorrelation)},
          {"input_crosscorrelation", to_vector(r.input_residual_crosscorrelation)},
          {"autocorrelation_exceedances", r.autocorrelation_exceedances},
          {"crosscorrelation_exceedances", r.crosscorrelation_exceedances},
          {"allowed_exceedances", r.allowed_exceedances},
          {"portmanteau_statistic", r.portmanteau_statistic},
          {"portmanteau_threshold", r.portmanteau_threshold},
          {"white", r.residuals_white},
          {"uncorrelated_with_input", r.residuals_uncorrelated_with_input},
          {"pass", r.passes()}};
}

nlohmann::json ranking_json(const std::vector<sysid::OrderSearchRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const sysid::OrderSearchRow& row : rows) {
    out.push_back({{"orders", orders_json(row.orders)},
                   {"parameters", row.orders.parameter_count()},
                   {"validation_fit_percent", row.validation_fit_percent},
                   {"estimation_loss", row.estimation_loss},
                   {"aic", row.aic},
                   {"fpe", row.fpe},
                   {"residuals_white", row.residuals_white},
                   {"candidate", row.within_tolerance}});
  }
  return out;
}

nlohmann::json family_json(const FamilyIdentification& f) {
  return {{"family", sysid::to_string(f.family)},
          {"orders", orders_json(f.model.orders())},
          {"a", to_vector(f.model.a())},
          {"b", to_vector(f.model.b())},
          {"c", to_vector(f.model.c())},
          {"noise_variance", f.model.noise_variance()},
          {"estimation_fit", fit_json(f.estimation_fit)},
          {"validation_fit", fit_json(f.validation_fit)},
          {"validation_residuals", residuals_json(f.validation_residuals)},
          {"structures_searched", f.structures_searched},
          {"ranking", ranking_json(f.ranking)}};
}

// "1 - 1.295 z^-1 + 0.003601 z^-2": coefficient i multiplies z^-(first_power + i).
std::string polynomial_text(const Eigen::VectorXd& coefficients, int first_power) {
  std::string text;
  for (Eigen::Index i = 0; i < coefficients.size(); ++i) {
    const double value = coefficients(i);
    const int power = first_power + static_cast<int>(i);
    const std::string magnitude = fmt::format("{:.6g}", text.empty() ? value : std::abs(value));
    if (!text.empty()) text += value < 0.0 ? " - " : " + ";
    text += power == 0 ? magnitude : fmt::format("{} z^-{}", magnitude, power);
  }
  return text.empty() ? "0" : text;
}

std::string yes_no(bool value) { return value ? "yes" : "no"; }

std::string label(const FamilyIdentification& f) {
  return fmt::format("{} {}", sysid::to_string(f.family), f.model.orders().to_string());
}

// Measured validation force and each family's free-run output against record time.
LineChart validation_chart(const IdentificationReport& report, const sysid::IoData& validation) {
  std::string orders;
  for (const FamilyIdentification& f : report.families) {
    orders += (orders.empty() ? "" : ", ") + label(f);
  }
  // Orders in the title, short legend labels: PLplot's legend below the axes is as wide as its
  // longest labels and is clipped at the page edge.
  LineChart chart{"Free-run simulation on validation data: " + orders, "time [s]", "force [N]", {}};
  std::vector<double> t_s(validation.samples());
  for (int i = 0; i < validation.samples(); ++i) {
    t_s[i] = (report.estimation_samples + i) * report.sample_time_s;
  }
  Eigen::VectorXd measured = validation.y.array() + report.output_offset_n;
  chart.series.push_back({"measured", t_s, to_vector(measured), Series::Style::kLine, kForeground});
  // Dashed on top: at fits above 99 % the lines coincide, and the dashes keep both visible.
  for (size_t i = 0; i < report.families.size(); ++i) {
    const FamilyIdentification& f = report.families[i];
    const Eigen::VectorXd simulated =
        f.model.simulate_from(validation.u, validation.y).array() + report.output_offset_n;
    chart.series.push_back({fmt::format("{}, fit {:.2f} %", sysid::to_string(f.family),
                                        f.validation_fit.simulation_percent),
                            t_s, to_vector(simulated), Series::Style::kDashed, series_colour(i)});
  }
  return chart;
}

// Each family's residual autocorrelation r_ee from lag 1 (r_ee(0) = 1 by definition and would
// flatten the rest) and input-residual cross-correlation r_eu from lag 0, with the best model's
// band (the others' differ only by their few start-up samples).
LineChart residual_chart(const IdentificationReport& report) {
  const FamilyIdentification& best = report.families[report.best_family];
  const sysid::ResidualAnalysis& best_r = best.validation_residuals;
  LineChart chart{fmt::format("Residual correlations on validation data (99 % band "
                              "+-2.58/sqrt(N), N = {})",
                              best_r.samples),
                  "lag [samples]",
                  "normalised correlation",
                  {}};
  for (size_t i = 0; i < report.families.size(); ++i) {
    const FamilyIdentification& f = report.families[i];
    const sysid::ResidualAnalysis& r = f.validation_residuals;
    std::vector<double> lags, r_ee, lags_eu, r_eu;
    for (int lag = 0; lag <= r.max_lag; ++lag) {
      if (lag > 0) {
        lags.push_back(lag);
        r_ee.push_back(r.residual_autocorrelation(lag));
      }
      lags_eu.push_back(lag);
      r_eu.push_back(r.input_residual_crosscorrelation(lag));
    }
    chart.series.push_back(
        {label(f) + " r_ee", lags, r_ee, Series::Style::kLine, series_colour(2 * i)});
    chart.series.push_back(
        {label(f) + " r_eu", lags_eu, r_eu, Series::Style::kLine, series_colour(2 * i + 1)});
  }
  // Both edges of the band as one series (a NaN breaks the line), so one legend entry.
  const double m = best_r.max_lag, bound = best_r.confidence_bound;
  chart.series.push_back({"99 % band",
                          {0.0, m, m, 0.0, m},
                          {bound, bound, std::nan(""), -bound, -bound},
                          Series::Style::kDashed,
                          kForeground});
  return chart;
}

void append(std::vector<std::filesystem::path>& all, std::vector<std::filesystem::path> more) {
  all.insert(all.end(), more.begin(), more.end());
}

}  // namespace

nlohmann::json to_json(const IdentificationReport& report) {
  nlohmann::json families = nlohmann::json::array();
  for (const FamilyIdentification& f : report.families) families.push_back(family_json(f));
  nlohmann::json out = {{"sample_time_s", report.sample_time_s},
                        {"estimation_samples", report.estimation_samples},
                        {"validation_samples", report.validation_samples},
                        {"mean_removal", sysid::to_string(report.mean_removal)},
                        {"input_offset", report.input_offset},
                        {"output_offset_n", report.output_offset_n},
                        {"families", families}};
  if (!report.families.empty()) {
    out["best_family"] = sysid::to_string(report.families[report.best_family].family);
  }
  return out;
}

std::string summary_markdown(const IdentificationReport& report) {
  const double ts = report.sample_time_s;
  std::string text = "# Force-loop identification\n\n";
  text += fmt::format(
      "{} samples at Ts = {} s: estimation on the first {} ({:.2f} s), validation on the last "
      "{} ({:.2f} s). Means removed: {}.\n\n",
      report.estimation_samples + report.validation_samples, ts, report.estimation_samples,
      report.estimation_samples * ts, report.validation_samples, report.validation_samples * ts,
      sysid::to_string(report.mean_removal));
  text +=
      "| family | [na nb nc nk] | fit estimation % | fit validation % | fit validation 1-step % "
      "| residuals white | uncorrelated with u | residual tests |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const FamilyIdentification& f : report.families) {
    const sysid::ResidualAnalysis& r = f.validation_residuals;
    text += fmt::format("| {} | {} | {:.2f} | {:.2f} | {:.4f} | {} | {} | {} |\n",
                        sysid::to_string(f.family), f.model.orders().to_string(),
                        f.estimation_fit.simulation_percent, f.validation_fit.simulation_percent,
                        f.validation_fit.one_step_percent, yes_no(r.residuals_white),
                        yes_no(r.residuals_uncorrelated_with_input), r.passes() ? "pass" : "fail");
  }
  if (report.families.empty()) return text;
  text += fmt::format(
      "\nFits are free-run simulation unless marked 1-step. Chosen: **{}** (residual tests "
      "first, then free-run validation fit).\n\n## Polynomials\n",
      label(report.families[report.best_family]));
  for (const FamilyIdentification& f : report.families) {
    text += fmt::format("\n{}:\n\n- `A(z) = {}`\n- `B(z) = {}`\n- `C(z) = {}`\n", label(f),
                        polynomial_text(f.model.a(), 0), polynomial_text(f.model.b(), f.model.nk()),
                        polynomial_text(f.model.c(), 0));
  }
  return text;
}

std::vector<std::filesystem::path> write_identification_outputs(
    const IdentificationReport& report, const Eigen::VectorXd& u, const Eigen::VectorXd& y,
    double ts_s, const std::filesystem::path& out_dir) {
  if (report.families.empty()) {
    throw std::invalid_argument("write_identification_outputs: the report has no family");
  }
  if (ts_s != report.sample_time_s) {
    throw std::invalid_argument(
        fmt::format("write_identification_outputs: ts_s {} s is not the report's {} s", ts_s,
                    report.sample_time_s));
  }
  const sysid::IoData validation = sysid::validation_record(report, u, y);
  std::filesystem::create_directories(out_dir);
  std::vector<std::filesystem::path> files{out_dir / "identification.json", out_dir / "summary.md"};
  write_text_file(files[0], to_json(report).dump(2) + "\n");
  write_text_file(files[1], summary_markdown(report));
  append(files, write_line_chart(validation_chart(report, validation), out_dir / "validation"));
  append(files, write_line_chart(residual_chart(report), out_dir / "residuals"));
  return files;
}

}  // namespace testbed::report
