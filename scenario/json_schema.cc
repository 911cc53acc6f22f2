#include "scenario/json_schema.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <utility>

#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace testbed::scenario {

namespace {

using nlohmann::json;

// Longest suffix first: `_N_s_m` before `_m`.
constexpr std::array<std::pair<const char*, const char*>, 19> kUnits{{
    {"_N_s_m", "N s/m"}, {"_m_s2", "m/s^2"}, {"_rad_s", "rad/s"}, {"_N_m", "N/m"}, {"_m_s", "m/s"},
    {"_N_s", "N s"},     {"_1_s", "1/s"},    {"_N2", "N^2"},      {"_Nm", "N m"},  {"_hz", "Hz"},
    {"_rad", "rad"},     {"_deg", "deg"},    {"_px", "px"},       {"_kg", "kg"},   {"_mm", "mm"},
    {"_s", "s"},         {"_m", "m"},        {"_N", "N"},         {"_fps", "1/s"},
}};

void apply_limits(json& schema, const checks::Limits& l) {
  if (l.minimum) schema["minimum"] = *l.minimum;
  if (l.maximum) schema["maximum"] = *l.maximum;
  if (l.exclusive_minimum) schema["exclusiveMinimum"] = *l.exclusive_minimum;
  if (!l.choices.empty()) schema["enum"] = l.choices;
}

class JsonSchemaWriter {
 public:
  explicit JsonSchemaWriter(json& object) : object_(object) {
    object_["type"] = "object";
    object_["additionalProperties"] = false;
    object_["properties"] = json::object();
  }

  template <class T>
  void field(const char* key, T& value, checks::Check<T> check = {}) {
    json& p = object_["properties"][key];
    if constexpr (is_optional_section<T>::value) {
      typename T::value_type section;
      describe_section(p, section, true);
    } else if constexpr (is_section_list<T>::value) {
      // A list of sections; a list nested in its own items (a program's repeat) is described
      // once, inside it as a list of objects.
      p = {{"type", "array"}};
      describe_list_items(p["items"], value);
    } else if constexpr (has_visit<T>::value) {
      JsonSchemaWriter child(p);
      value.visit(child);
    } else {
      describe(p, value);
      const checks::Limits& l = check.limits();
      if (p["type"] == "array") {
        if (l.items) p["minItems"] = p["maxItems"] = *l.items;
        apply_limits(p["items"], l);
      } else {
        apply_limits(p, l);
      }
      const std::string unit = unit_of_key(key);
      if (!unit.empty()) {
        p["x-unit"] = unit;
        p["description"] = "unit: " + unit;
      }
    }
  }

  // The name (its choices) and every alternative's section, each optional; a section of
  // another alternative than the name's is invalid (dependentSchemas: the section requires the
  // name to be its own).
  template <class Variant>
  void choice(const char* key, std::string& name, Variant&) {
    using C = Choices<Variant>;
    field(key, name, checks::one_of(C::names()));
    C::for_each([&]<class S>(std::type_identity<S>) {
      if (!has_section<S>()) return;
      S section;
      JsonSchemaWriter child(object_["properties"][S::kName]);
      section.visit(child);
      object_["dependentSchemas"][S::kName] = {{"required", json::array({key})},
                                               {"properties", {{key, {{"const", S::kName}}}}}};
    });
  }

 private:
  // A section; with a shorthand (`move_to: jig`) also its shorthand field's value alone, and
  // for an optional section (a program step) also no value (`approach:`).
  template <class S>
  static void describe_section(json& p, S& section, bool optional = false) {
    json object;
    JsonSchemaWriter child(object);
    section.visit(child);
    json any = json::array({object});
    if constexpr (has_shorthand<S>::value) any.push_back(object["properties"][S::kShorthand]);
    if (optional) any.push_back({{"type", "null"}});
    p = any.size() == 1 ? object : json{{"anyOf", any}};
  }
  // A list of sections: each item a section, or the name of one of its keys alone.
  template <class S>
  static void describe_list_items(json& items, std::vector<S>&) {
    static int depth = 0;
    if (depth > 0) {
      items = {{"type", json::array({"object", "string"})}};
      return;
    }
    ++depth;
    S element;
    json object;
    describe_section(object, element);
    KeyLister keys;
    element.visit(keys);
    items = {{"anyOf", json::array({object, {{"type", "string"}, {"enum", keys.keys}}})}};
    --depth;
  }
  static void describe(json& p, double v) { p = {{"type", "number"}, {"default", v}}; }
  static void describe(json& p, int v) { p = {{"type", "integer"}, {"default", v}}; }
  static void describe(json& p, int64_t v) { p = {{"type", "integer"}, {"default", v}}; }
  static void describe(json& p, bool v) { p = {{"type", "boolean"}, {"default", v}}; }
  static void describe(json& p, const std::string& v) { p = {{"type", "string"}, {"default", v}}; }
  static void describe(json& p, const std::vector<double>& v) {
    p = {{"type", "array"}, {"items", {{"type", "number"}}}, {"default", v}};
  }
  static void describe(json& p, const std::vector<std::string>& v) {
    p = {{"type", "array"}, {"items", {{"type", "string"}}}, {"default", v}};
  }

  json& object_;
};

}  // namespace

std::string unit_of_key(const std::string& key) {
  for (const auto& [suffix, unit] : kUnits) {
    const std::string s(suffix);
    if (key.size() > s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0) return unit;
  }
  return {};
}

std::string scenario_json_schema() {
  json schema;
  Scenario defaults;
  JsonSchemaWriter writer(schema);
  defaults.visit(writer);
  json out{{"$schema", "https://json-schema.org/draft/2020-12/schema"},
           {"$id", "testbed-scenario.schema.json"},
           {"title", "testbed scenario"},
           {"description",
            "A testbed scenario file (YAML). Every key is optional; the defaults are the C++ "
            "ones (scenario/scenario.h). Units are in the key names."}};
  out.update(schema);
  return out.dump(2) + "\n";
}

}  // namespace testbed::scenario
