#pragma once
// metrics.json as the report sees it: loaded with errors naming the file, flattened to
// dotted keys ("tracking.draw_tip_error_rms_mm", "run.phases[1].name") so nested sections of
// any shape (including future ones such as "lines") show up without code changes.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace testbed::report {

struct FlatMetric {
  std::string key;       // dotted path, array elements as [i]
  nlohmann::json value;  // a scalar (number, string, bool or null)
};

// Parses `file`; throws std::runtime_error naming it if it is missing or not valid JSON.
nlohmann::json load_metrics(const std::filesystem::path& file);

// Every scalar leaf in document order (nlohmann sorts object keys, so the order is stable).
std::vector<FlatMetric> flatten_metrics(const nlohmann::json& metrics);

// The leaf at a dotted key as a number, if it is present and numeric.
std::optional<double> metric_number(const std::vector<FlatMetric>& flat, const std::string& key);
// The leaf at a dotted key formatted for display, or nullopt if absent.
std::optional<std::string> metric_text(const std::vector<FlatMetric>& flat, const std::string& key);

// A scalar for people: integers without a decimal point, other numbers to 6 significant digits
// (full precision of a 0.030791269918 mm error is noise to a reader), strings verbatim.
std::string format_value(const nlohmann::json& value);
std::string format_number(double value);
// For pages (report.html): the digits that mean something. Three significant digits
// (0.0559, 2.34; 1818 above 100), the order of magnitude alone below 1e-3 (1e-4: there zero is the
// point), integers as they are, NaN as "-". Data files keep format_number's precision.
std::string format_for_page(double value);
std::string format_value_for_page(const nlohmann::json& value);

}  // namespace testbed::report
