#include "scenario/loader.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace testbed::scenario {
namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  return parts;
}

// Puts one "a.b.c=value" override into the YAML tree before the schema reads it, so an
// override is checked exactly like a value in the file.
void apply_override(YAML::Node& root, const std::string& text, SourceMap& sources) {
  const auto eq = text.find('=');
  const std::string where = "--set " + text;
  if (eq == std::string::npos || eq == 0) {
    throw ScenarioError(where, "", "expected key.path=value, e.g. control.rate_hz=250");
  }
  const std::string key_path = text.substr(0, eq);
  const std::vector<std::string> keys = split_path(key_path);
  for (const auto& k : keys) {
    if (k.empty()) throw ScenarioError(where, key_path, "empty key in the key path");
  }
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    // The parser's mark is in the value's text: name its column in the argument.
    throw ScenarioError(override_where(text, e.mark), key_path,
                        fmt::format("value is not valid YAML: {}", e.msg));
  }
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    YAML::Node next = chain.back()[keys[i]];
    if (next.IsDefined() && !next.IsNull() && !next.IsMap()) {
      throw ScenarioError(where, key_path, fmt::format("'{}' is not a section", keys[i]));
    }
    if (!next.IsDefined() || next.IsNull()) {
      chain.back()[keys[i]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[keys[i]];
    }
    chain.push_back(next);
  }
  chain.back()[keys.back()] = value;
  sources.add_override(key_path, text);
}

}  // namespace

LoadedScenario parse_scenario(const std::string& yaml_text, const std::string& file_label,
                              const std::vector<std::string>& overrides) {
  LoadedScenario loaded{Scenario{}, SourceMap(file_label), file_label};
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(fmt::format("{}:{}:{}", file_label, e.mark.line + 1, e.mark.column + 1), "",
                        fmt::format("YAML syntax error: {}", e.msg));
  }
  if (root.IsNull() || !root.IsDefined()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    throw ScenarioError(loaded.sources.where("", root.Mark()), "",
                        "a scenario is a map of sections (name:, cell:, task: ...)");
  }
  try {
    for (const auto& text : overrides) apply_override(root, text, loaded.sources);
    YamlReader reader(root, "", loaded.sources);
    loaded.scenario.visit(reader);
    reader.finish();
  } catch (const YAML::Exception& e) {
    // The reader checks types before converting; anything yaml-cpp still throws is bad input
    // too, never a crash.
    throw ScenarioError(fmt::format("{}:{}:{}", file_label, e.mark.line + 1, e.mark.column + 1), "",
                        fmt::format("unreadable YAML: {}", e.msg));
  }
  validate(loaded);
  return loaded;
}

LoadedScenario load_scenario(const std::filesystem::path& file,
                             const std::vector<std::string>& overrides) {
  std::ifstream in(file);
  if (!in) throw ScenarioError(file.string(), "", "cannot open the scenario file");
  std::stringstream text;
  text << in.rdbuf();
  LoadedScenario loaded = parse_scenario(text.str(), file.string(), overrides);
  loaded.file = file;
  return loaded;
}

void validate(const LoadedScenario& loaded) {
  const Scenario& s = loaded.scenario;
  const auto fail = [&](const std::string& key_path, const std::string& message) {
    throw ScenarioError(loaded.sources.where(key_path), key_path, message);
  };
  if (!s.task.home_q_rad.empty() && s.task.home_q_rad.size() != 6) {
    fail("task.home_q_rad", fmt::format("needs 6 joint angles, got {}", s.task.home_q_rad.size()));
  }
  const std::pair<const char*, const std::vector<double>*> joint_lists[] = {
      {"task.lines.start_q_rad", &s.task.lines.start_q_rad},
      {"task.lines.end_q_rad", &s.task.lines.end_q_rad},
      {"safety.joint_window_min_rad", &s.safety.joint_window_min_rad},
      {"safety.joint_window_max_rad", &s.safety.joint_window_max_rad}};
  for (const auto& [key, v] : joint_lists) {
    if (!v->empty() && v->size() != 6)
      fail(key, fmt::format("needs 6 joint angles, got {}", v->size()));
  }
  if (s.task.lines.start_q_rad.empty() != s.task.lines.end_q_rad.empty()) {
    fail(s.task.lines.start_q_rad.empty() ? "task.lines.end_q_rad" : "task.lines.start_q_rad",
         "give both taught configurations (start_q_rad and end_q_rad) or neither");
  }
  if (s.safety.joint_window_min_rad.empty() != s.safety.joint_window_max_rad.empty()) {
    fail("safety.joint_window_min_rad", "give both ends of the joint window or neither");
  }
  for (size_t i = 0; i < s.safety.joint_window_min_rad.size(); ++i) {
    if (s.safety.joint_window_min_rad[i] >= s.safety.joint_window_max_rad[i]) {
      fail("safety.joint_window_max_rad",
           fmt::format("joint {}: max {} <= min {}", i, s.safety.joint_window_max_rad[i],
                       s.safety.joint_window_min_rad[i]));
    }
  }
  if (s.task.lines.compression_m > s.tool.travel_m) {
    fail("task.lines.compression_m", fmt::format("{} m is more than the tool's travel ({} m)",
                                                 s.task.lines.compression_m, s.tool.travel_m));
  }
  if (s.task.square.compression_m > s.tool.travel_m) {
    fail("task.square.compression_m", fmt::format("{} m is more than the tool's travel ({} m)",
                                                  s.task.square.compression_m, s.tool.travel_m));
  }
  if (s.tool.tip_offset_m[2] <= 0.0) {
    fail("tool.tip_offset_m", "the tip must be in front of the flange (z > 0 in tool0)");
  }
  if (s.physics.timestep_s > 0.0 && s.physics.timestep_s > s.control.period_s()) {
    fail("control.rate_hz", fmt::format("{} Hz is faster than the physics rate ({} Hz)",
                                        s.control.rate_hz, 1.0 / s.physics.timestep_s));
  }
  if (s.name.empty()) fail("name", "must not be empty");
}

}  // namespace testbed::scenario
