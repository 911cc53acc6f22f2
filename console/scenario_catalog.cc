#include "console/scenario_catalog.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "scenario/loader.h"
#include "scenario/yaml_writer.h"

namespace testbed::console {

namespace fs = std::filesystem;

namespace {

// The comment block at the top of a scenario file (after the schema line): what it is, in the
// author's words, shown under the list.
std::string leading_comment(const fs::path& file) {
  std::ifstream in(file);
  std::string text, line;
  for (int n = 0; n < 40 && std::getline(in, line); ++n) {
    if (line.rfind("# yaml-language-server", 0) == 0) continue;
    if (line.rfind("#", 0) != 0) break;
    const std::string body = line.size() > 2 ? line.substr(2) : "";
    text += (text.empty() ? "" : " ") + body;
  }
  return text;
}

// Repeat counts and visited sensors of a program, in order, read from its YAML.
void walk_program(const YAML::Node& steps, const std::vector<std::string>& bench,
                  std::vector<int>& repeats, std::vector<std::string>& sensors,
                  bool& top_level_for_each, bool top) {
  if (!steps.IsSequence()) return;
  for (const YAML::Node& step : steps) {
    if (!step.IsMap()) continue;
    for (const auto& kv : step) {
      const std::string key = kv.first.as<std::string>("");
      const YAML::Node& v = kv.second;
      if (key == "move_to") {
        const YAML::Node s = v.IsMap() ? v["sensor"] : v;
        if (s && s.IsScalar()) sensors.push_back(s.as<std::string>());
      } else if (key == "repeat" && v.IsMap()) {
        if (v["times"] && v["times"].IsScalar()) repeats.push_back(v["times"].as<int>(1));
        walk_program(v["steps"], bench, repeats, sensors, top_level_for_each, false);
      } else if (key == "for_each_sensor") {
        if (top) top_level_for_each = true;
        const YAML::Node listed = v.IsMap() ? v["sensors"] : YAML::Node();
        if (listed && listed.IsSequence() && listed.size() > 0) {
          for (const YAML::Node& s : listed) sensors.push_back(s.as<std::string>(""));
        } else {
          sensors.insert(sensors.end(), bench.begin(), bench.end());
        }
        walk_program(v.IsMap() ? v["steps"] : v, bench, repeats, sensors, top_level_for_each,
                     false);
      }
    }
  }
}

void rewrite_program(YAML::Node steps, std::optional<int> repeats,
                     const std::optional<std::vector<std::string>>& order, bool top) {
  if (!steps.IsSequence()) return;
  for (YAML::Node step : steps) {
    if (!step.IsMap()) continue;
    if (YAML::Node r = step["repeat"]; r && r.IsMap()) {
      if (repeats) r["times"] = *repeats;
      rewrite_program(r["steps"], repeats, order, false);
    }
    if (YAML::Node f = step["for_each_sensor"]; f) {
      if (f.IsSequence()) {  // the shorthand: the steps alone
        YAML::Node m(YAML::NodeType::Map);
        m["steps"] = YAML::Clone(f);
        step["for_each_sensor"] = m;
        f = step["for_each_sensor"];
      }
      if (order && top) {
        YAML::Node list(YAML::NodeType::Sequence);
        for (const std::string& s : *order) list.push_back(s);
        f["sensors"] = list;
      }
      rewrite_program(f["steps"], repeats, order, false);
    }
  }
}

std::vector<std::string> image_choices(const fs::path& scenarios_dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(scenarios_dir / "images", ec)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp") {
      out.push_back("images/" + e.path().filename().string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A number an operator sets, in [min, max] (or [min, max) when max_exclusive), through `key`.
ParamSpec number_param(std::string name, std::string label, std::string unit, double min,
                       double max, double value, std::string key, std::string note = "",
                       bool max_exclusive = false) {
  ParamSpec p;
  p.name = std::move(name);
  p.label = std::move(label);
  p.unit = std::move(unit);
  p.min = min;
  p.max = max;
  p.max_exclusive = max_exclusive;
  p.default_value = value;
  p.set_key = std::move(key);
  p.note = std::move(note);
  return p;
}

ScenarioInfo describe(const fs::path& file) {
  ScenarioInfo info;
  info.id = file.stem().string();
  info.file = file;
  info.description = leading_comment(file);
  std::optional<scenario::LoadedScenario> loaded;
  try {
    loaded.emplace(scenario::load_scenario(file));
    scenario::validate(*loaded);
  } catch (const std::exception& e) {
    info.error = e.what();
    return info;
  }
  const scenario::Scenario& s = loaded->scenario;
  info.name = s.name;
  info.cell = s.cell;
  info.task = s.task.type;
  info.force_limit_N = s.safety.max_tool_force_N;
  // The devices from the schema's own writer: a device added to the schema shows up here, and
  // a backend added to the registry is just another name.
  const YAML::Node devices = YAML::Load(scenario::to_yaml(s.devices));
  for (const auto& kv : devices) {
    const std::string device = kv.first.as<std::string>();
    if (device == "tool_force" || device == "arm" || s.cell == "irb120_fingerprint") {
      info.devices.emplace_back(device, kv.second["backend"].as<std::string>("sim"));
    }
  }
  const std::string limit_note =
      fmt::format("below safety.max_tool_force_N = {} N", s.safety.max_tool_force_N);
  if (s.task.type == "fingerprint_program") {
    for (const auto& b : s.task.fingerprint.bench) info.bench.push_back(b.name);
    try {
      const YAML::Node root = YAML::LoadFile(file.string());
      info.program = YAML::Clone(root["task"]["fingerprint"]["program"]);
    } catch (const YAML::Exception&) {
    }
    std::vector<int> repeats;
    std::vector<std::string> sensors;
    bool for_each = false;
    walk_program(info.program, info.bench, repeats, sensors, for_each, true);
    info.params.push_back(number_param("force_N", "Force", "N", 0.01, s.safety.max_tool_force_N,
                                       s.task.fingerprint.force_N, "task.fingerprint.force_N",
                                       limit_note, true));
    ParamSpec order{"sensor_order",
                    "Sensors, in test order",
                    "sensors",
                    "",
                    0,
                    0,
                    false,
                    sensors,
                    info.bench,
                    for_each,
                    "",
                    for_each ? "the bench's sensors tested in this order"
                             : "this program names its sensors step by step"};
    info.params.push_back(order);
    if (!repeats.empty()) {
      ParamSpec rep = number_param(
          "repeats", "Presses per sensor (repeat count)", "", 1, 1000,
          *std::max_element(repeats.begin(), repeats.end()), "",
          fmt::format("every repeat of the program (now {})", fmt::join(repeats, ", ")));
      rep.kind = "integer";
      info.params.push_back(rep);
    }
  } else if (s.task.type == "force_control") {
    info.params.push_back(number_param("force_N", "Force reference (high level)", "N", 0.0,
                                       s.safety.max_tool_force_N, s.task.force.reference.high_N,
                                       "task.force.reference.high_N", limit_note, true));
  } else if (s.task.type == "draw_image") {
    info.params.push_back({"image", "Image", "choice", "", 0, 0, false, s.task.image.path,
                           image_choices(file.parent_path()), true, "task.image.path",
                           "a picture in the scenarios folder's images/"});
    info.params.push_back(number_param(
        "width_m", "Width on the paper", "m", 0.005, std::min(0.5, s.paper.size_m[0]),
        s.task.image.width_m, "task.image.width_m", "the height follows the image's aspect"));
    info.drawing = {{"image", s.task.image.path},
                    {"width_m", s.task.image.width_m},
                    {"paper_size_m", s.paper.size_m}};
  } else if (s.task.type == "draw_square") {
    info.params.push_back(number_param("side_m", "Side of the square", "m", 0.001, 0.2,
                                       s.task.square.side_m, "task.square.side_m"));
  } else if (s.task.type == "parallel_lines") {
    info.params.push_back(number_param("length_m", "Line length", "m", 0.001, 0.3,
                                       s.task.lines.length_m, "task.lines.length_m"));
  } else if (s.task.type == "hold") {
    info.params.push_back(
        number_param("hold_s", "Hold", "s", 0.0, 3600.0, s.task.hold_s, "task.hold_s"));
  }
  if (s.cell == "ur5_draw") {
    if (info.drawing.is_null()) info.drawing = {{"paper_size_m", s.paper.size_m}};
    info.drawing["paper_center_m"] = s.paper.center_m;
    info.drawing["paper_yaw_rad"] = s.paper.yaw_rad;
  }
  return info;
}

}  // namespace

std::vector<ScenarioInfo> load_catalog(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<ScenarioInfo> out;
  for (const fs::path& f : files) out.push_back(describe(f));
  return out;
}

const ScenarioInfo* find_scenario(const std::vector<ScenarioInfo>& catalog, const std::string& id) {
  for (const ScenarioInfo& s : catalog) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

nlohmann::json to_json(const ScenarioInfo& info, const fs::path& scenarios_dir) {
  (void)scenarios_dir;
  nlohmann::json devices = nlohmann::json::array();
  for (const auto& [d, b] : info.devices) devices.push_back({{"device", d}, {"backend", b}});
  nlohmann::json params = nlohmann::json::array();
  for (const ParamSpec& p : info.params) {
    nlohmann::json j{{"name", p.name},
                     {"label", p.label},
                     {"kind", p.kind},
                     {"unit", p.unit},
                     {"default", p.default_value},
                     {"editable", p.editable},
                     {"set_key", p.set_key},
                     {"note", p.note}};
    if (p.kind == "number" || p.kind == "integer") {
      j["min"] = p.min;
      j["max"] = p.max;
      j["max_exclusive"] = p.max_exclusive;
    }
    if (!p.choices.empty()) j["choices"] = p.choices;
    params.push_back(j);
  }
  nlohmann::json j{{"id", info.id},
                   {"file", info.file.filename().string()},
                   {"name", info.name},
                   {"cell", info.cell},
                   {"task", info.task},
                   {"description", info.description},
                   {"devices", devices},
                   {"bench", info.bench},
                   {"params", params},
                   {"force_limit_N", info.force_limit_N},
                   {"runnable", info.error.empty()}};
  if (!info.error.empty()) j["error"] = info.error;
  if (!info.drawing.is_null()) j["drawing"] = info.drawing;
  return j;
}

int captures_planned(const YAML::Node& steps, std::size_t bench_size) {
  if (!steps.IsSequence()) return 0;
  int n = 0;
  for (const YAML::Node& step : steps) {
    if (!step.IsMap()) continue;
    if (const YAML::Node p = step["press"];
        p && p.IsMap() && p["until"] && p["until"].as<std::string>("") == "capture") {
      ++n;
    }
    if (const YAML::Node r = step["repeat"]; r && r.IsMap()) {
      n += std::clamp(r["times"].as<int>(1), 0, 100000) * captures_planned(r["steps"], bench_size);
    }
    if (const YAML::Node f = step["for_each_sensor"]; f) {
      const YAML::Node listed = f.IsMap() ? f["sensors"] : YAML::Node();
      const std::size_t sensors =
          listed && listed.IsSequence() && listed.size() > 0 ? listed.size() : bench_size;
      n += static_cast<int>(sensors) * captures_planned(f.IsMap() ? f["steps"] : f, bench_size);
    }
  }
  return n;
}

std::string program_override(const YAML::Node& program, std::optional<int> repeats,
                             const std::optional<std::vector<std::string>>& order) {
  YAML::Node copy = YAML::Clone(program);
  rewrite_program(copy, repeats, order, true);
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << copy;
  return std::string("task.fingerprint.program=") + out.c_str();
}

}  // namespace testbed::console
