#include "console/run_request.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "scenario/loader.h"

namespace testbed::console {

namespace {

constexpr std::size_t kMaxSensors = 64;
constexpr std::size_t kMaxString = 256;

RequestError bad(int status, std::string field, std::string message) {
  return {status, std::move(field), std::move(message)};
}

std::string number_text(double v) { return fmt::format("{}", v); }

// A param's value, checked against its spec; on success appends its override (or records the
// program change) and returns nothing.
std::optional<RequestError> apply_param(const ParamSpec& p, const nlohmann::json& v,
                                        std::vector<std::string>& overrides,
                                        std::optional<int>& repeats,
                                        std::optional<std::vector<std::string>>& order) {
  const std::string field = "params." + p.name;
  if (!p.editable) return bad(422, field, p.name + " cannot be changed here: " + p.note);
  if (p.kind == "number" || p.kind == "integer") {
    if (!v.is_number()) return bad(422, field, p.name + " must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) return bad(422, field, p.name + " must be finite");
    if (p.kind == "integer" && (x != std::floor(x))) {
      return bad(422, field, p.name + " must be a whole number");
    }
    const bool above = p.max_exclusive ? x >= p.max : x > p.max;
    if (x < p.min || above) {
      return bad(
          422, field,
          fmt::format("{} = {} {} is outside [{}, {}{}{}", p.name, x, p.unit, p.min, p.max,
                      p.max_exclusive ? ")" : "]", p.note.empty() ? "" : " (" + p.note + ")"));
    }
    if (p.name == "repeats") {
      repeats = static_cast<int>(x);
    } else {
      overrides.push_back(p.set_key + "=" + number_text(x));
    }
    return std::nullopt;
  }
  if (p.kind == "choice") {
    if (!v.is_string() || v.get<std::string>().size() > kMaxString) {
      return bad(422, field, p.name + " must be a string");
    }
    const std::string s = v.get<std::string>();
    if (std::find(p.choices.begin(), p.choices.end(), s) == p.choices.end() &&
        s != p.default_value.get<std::string>()) {
      return bad(422, field, fmt::format("{} '{}' is not one of the offered ones", p.name, s));
    }
    overrides.push_back(p.set_key + "=" + s);
    return std::nullopt;
  }
  if (p.kind == "sensors") {
    if (!v.is_array()) return bad(422, field, p.name + " must be a list of sensor names");
    if (v.empty() || v.size() > kMaxSensors) {
      return bad(422, field, fmt::format("{} needs 1 to {} sensors", p.name, kMaxSensors));
    }
    std::vector<std::string> names;
    std::set<std::string> seen;
    for (const auto& e : v) {
      if (!e.is_string()) return bad(422, field, p.name + " must be a list of sensor names");
      const std::string s = e.get<std::string>();
      if (std::find(p.choices.begin(), p.choices.end(), s) == p.choices.end()) {
        return bad(422, field,
                   fmt::format("{}: '{}' is not a sensor of the bench ({})", p.name,
                               s.substr(0, kMaxString), fmt::join(p.choices, ", ")));
      }
      if (!seen.insert(s).second) {
        return bad(422, field, fmt::format("{}: '{}' is listed twice", p.name, s));
      }
      names.push_back(s);
    }
    order = names;
    return std::nullopt;
  }
  return bad(422, field, "unsupported parameter kind " + p.kind);
}

}  // namespace

std::variant<StartRequest, RequestError> parse_start_request(
    const std::string& body, const std::vector<ScenarioInfo>& catalog) {
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return bad(400, "body", "the request body is not valid JSON");
  if (!j.is_object()) return bad(400, "body", "the request body must be a JSON object");
  for (const auto& [key, value] : j.items()) {
    if (key != "scenario" && key != "params") {
      return bad(
          400, key,
          fmt::format("unknown field '{}' (expected scenario, params)", key.substr(0, kMaxString)));
    }
  }
  if (!j.contains("scenario") || !j["scenario"].is_string()) {
    return bad(400, "scenario", "scenario (a string: the scenario's id) is required");
  }
  const std::string id = j["scenario"].get<std::string>();
  const ScenarioInfo* info = find_scenario(catalog, id);
  if (!info) {
    return bad(404, "scenario",
               fmt::format("no scenario '{}' in the scenarios folder", id.substr(0, kMaxString)));
  }
  if (!info->error.empty()) return bad(422, "scenario", info->error);
  StartRequest out;
  out.scenario = info;
  std::optional<int> repeats;
  std::optional<std::vector<std::string>> order;
  if (j.contains("params")) {
    const nlohmann::json& params = j["params"];
    if (!params.is_object()) return bad(400, "params", "params must be a JSON object");
    for (const auto& item : params.items()) {
      // (Not a structured binding: clang cannot capture one in the lambda below.)
      const std::string& name = item.key();
      const nlohmann::json& value = item.value();
      const auto spec = std::find_if(info->params.begin(), info->params.end(),
                                     [&](const ParamSpec& p) { return p.name == name; });
      if (spec == info->params.end()) {
        return bad(422, "params." + name.substr(0, kMaxString),
                   fmt::format("'{}' is not a parameter of {}", name.substr(0, kMaxString), id));
      }
      // The default, sent back unchanged, is no change (the page sends every field).
      if (value == spec->default_value) continue;
      if (auto e = apply_param(*spec, value, out.overrides, repeats, order)) return *e;
    }
  }
  if (repeats || order) out.overrides.push_back(program_override(info->program, repeats, order));
  if (info->program) {
    const std::string o = program_override(info->program, repeats, order);
    out.captures_planned =
        captures_planned(YAML::Load(o.substr(o.find('=') + 1)), info->bench.size());
  }
  // The scenario library has the last word before anything starts, as for `testbed validate`.
  try {
    scenario::validate(scenario::load_scenario(info->file, out.overrides));
  } catch (const std::exception& e) {
    return bad(422, "params", e.what());
  }
  return out;
}

}  // namespace testbed::console
