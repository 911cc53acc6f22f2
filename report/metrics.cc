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

}  // namespace testbed::report
