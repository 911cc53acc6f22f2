#pragma once
// The scenarios folder as the console offers it: each scenario file with its cell, task, the
// backends of its devices, and the few parameters an operator changes before a run (seed 2's
// GUI: the force text box, the sensors and their order, the repeat count; for drawings the
// image and its size), each with its default and its limits.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace testbed::console {

// One operator parameter. kind: number | integer | sensors (an ordered list of bench sensors)
// | choice (one of `choices`).
struct ParamSpec {
  std::string name;  // the field of POST /api/run's params
  std::string label;
  std::string kind = "number";
  std::string unit;
  double min = 0.0, max = 0.0;  // number/integer: inclusive, except where max_exclusive
  bool max_exclusive = false;
  nlohmann::json default_value;
  std::vector<std::string> choices;  // choice, sensors
  bool editable = true;
  std::string set_key;  // the scenario key it sets (empty: the program is rewritten)
  std::string note;
};

struct ScenarioInfo {
  std::string id;  // the file's stem; POST /api/run names it
  std::filesystem::path file;
  std::string name, cell, task, description;
  std::string error;  // the file does not load: why (it is listed, not runnable)
  std::vector<std::pair<std::string, std::string>> devices;  // device, backend
  std::vector<std::string> bench;                            // fingerprint sensors, in order
  std::vector<ParamSpec> params;
  YAML::Node program;  // task.fingerprint.program as written in the file (for rewriting)
  double force_limit_N = 0.0;
  nlohmann::json drawing;  // image (a file under the scenarios folder), width_m, paper size_m
};

// Every *.yaml directly in `dir`, sorted by name (sweep files in subfolders are not runs).
std::vector<ScenarioInfo> load_catalog(const std::filesystem::path& dir);
const ScenarioInfo* find_scenario(const std::vector<ScenarioInfo>& catalog, const std::string& id);
nlohmann::json to_json(const ScenarioInfo& info, const std::filesystem::path& scenarios_dir);

// The `--set task.fingerprint.program=...` that gives every repeat `repeats` times (when set)
// and the top-level for_each_sensor steps the sensor order `order` (when set).
std::string program_override(const YAML::Node& program, std::optional<int> repeats,
                             const std::optional<std::vector<std::string>>& order);

// The captures a program will take (press steps `until: capture`, times their repeats and
// sensors), as the page's progress; `bench_size` for a for_each_sensor without a list.
int captures_planned(const YAML::Node& program, std::size_t bench_size);

}  // namespace testbed::console
