#include "report/metrics.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace testbed::report {
namespace {

void flatten_into(const nlohmann::json& node, const std::string& key,
                  std::vector<FlatMetric>& out) {
  if (node.is_object()) {
    for (const auto& [name, child] : node.items()) {
      flatten_into(child, key.empty() ? name : key + "." + name, out);
    }
  } else if (node.is_array()) {
    for (size_t i = 0; i < node.size(); ++i) {
      flatten_into(node[i], fmt::format("{}[{}]", key, i), out);
    }
  } else {
    out.push_back({key, node});
  }
}

const FlatMetric* find_metric(const std::vector<FlatMetric>& flat, const std::string& key) {
  for (const FlatMetric& m : flat) {
    if (m.key == key) return &m;
  }
  return nullptr;
}

}  // namespace

nlohmann::json load_metrics(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open metrics", file.string()));
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("{}: invalid JSON: {}", file.string(), e.what()));
  }
}

std::vector<FlatMetric> flatten_metrics(const nlohmann::json& metrics) {
  std::vector<FlatMetric> out;
  flatten_into(metrics, "", out);
  return out;
}

std::optional<double> metric_number(const std::vector<FlatMetric>& flat, const std::string& key) {
  const FlatMetric* m = find_metric(flat, key);
  if (!m || !m->value.is_number()) return std::nullopt;
  return m->value.get<double>();
}

std::optional<std::string> metric_text(const std::vector<FlatMetric>& flat,
                                       const std::string& key) {
  const FlatMetric* m = find_metric(flat, key);
  if (!m) return std::nullopt;
  return format_value(m->value);
}

std::string format_number(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == std::floor(value) && std::fabs(value) < 1e15) {
    return fmt::format("{}", static_cast<long long>(value));
  }
  return fmt::format("{:.6g}", value);
}

std::string format_value(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_null()) return "null";
  if (value.is_number_integer()) return value.dump();
  if (value.is_number()) return format_number(value.get<double>());
  return value.dump();
}

std::string format_for_page(double value) {
  if (std::isnan(value)) return "-";
  if (value == 0.0) return "0";
  if (value == std::floor(value) && std::abs(value) < 1e6) return fmt::format("{:.0f}", value);
  // Where zero is the point, the order of magnitude is all a reader needs.
  if (std::abs(value) < 1e-3) {
    std::string s = fmt::format("{:.0e}", value);
    for (const char* from : {"e-0", "e+0"}) {
      if (const auto at = s.find(from); at != std::string::npos) s.erase(at + 2, 1);
    }
    return s;
  }
  if (std::abs(value) >= 100.0) return fmt::format("{:.0f}", value);  // 1818, not 1.82e+03
  return fmt::format("{:.3g}", value);
}

std::string format_value_for_page(const nlohmann::json& value) {
  if (value.is_number_float()) return format_for_page(value.get<double>());
  return format_value(value);
}

}  // namespace testbed::report
