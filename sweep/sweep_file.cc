#include "sweep/sweep_file.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "scenario/scenario_error.h"

namespace testbed::sweep {

namespace fs = std::filesystem;

namespace {

using scenario::ScenarioError;

// The sweep file's name with a node's position, as scenario errors spell it.
class Located {
 public:
  explicit Located(std::string file) : file_(std::move(file)) {}
  std::string where(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    if (m.line < 0) return file_;
    return fmt::format("{}:{}:{}", file_, m.line + 1, m.column + 1);
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key,
                         const std::string& message) const {
    throw ScenarioError(where(n), key, message);
  }
  // Throws for a key of `map` not in `allowed`.
  void only_keys(const YAML::Node& map, const std::string& path,
                 const std::set<std::string>& allowed) const {
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, path.empty() ? k : path + "." + k,
             fmt::format("unknown key (expected one of: {})", list));
      }
    }
  }
  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a number");
    const std::string text = n.Scalar();
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v)) {
      fail(n, key, fmt::format("expected a number, got '{}'", text));
    }
    return v;
  }
  int64_t integer(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (v != std::floor(v) || std::fabs(v) > 1e15) {
      fail(n, key, fmt::format("expected an integer, got '{}'", n.Scalar()));
    }
    return static_cast<int64_t>(v);
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a text value");
    return n.Scalar();
  }
  YAML::Node map(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) fail(n, key, "expected a section (a map of keys)");
    return n;
  }

 private:
  std::string file_;
};

// A value as `--set` takes it: scalars verbatim, lists and maps in YAML flow style.
std::string override_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

void check_key_path(const Located& at, const YAML::Node& n, const std::string& key) {
  if (key.empty() || key.front() == '.' || key.back() == '.' ||
      key.find("..") != std::string::npos || key.find('=') != std::string::npos) {
    at.fail(n, key, "not a key path (expected section.key, e.g. control.rate_hz)");
  }
}

// A range `{from, to, count[, scale: log]}` or `{from, to, step}` (step 1 if neither): integers
// stay integers when from, to and step are.
std::vector<std::string> range_values(const Located& at, const YAML::Node& n,
                                      const std::string& key) {
  at.only_keys(n, key, {"from", "to", "count", "step", "scale"});
  if (!n["from"] || !n["to"]) at.fail(n, key, "a range needs from: and to:");
  const double from = at.number(n["from"], key + ".from");
  const double to = at.number(n["to"], key + ".to");
  const bool log_scale = n["scale"] && at.text(n["scale"], key + ".scale") == "log";
  if (n["scale"] && !log_scale && n["scale"].Scalar() != "linear") {
    at.fail(n["scale"], key + ".scale", "expected linear or log");
  }
  std::vector<std::string> values;
  if (n["count"]) {
    if (n["step"]) at.fail(n["step"], key + ".step", "give count: or step:, not both");
    const int64_t count = at.integer(n["count"], key + ".count");
    if (count < 1 || count > 100000) at.fail(n["count"], key + ".count", "expected 1 to 100000");
    if (log_scale && (from <= 0 || to <= 0)) {
      at.fail(n, key, "a log range needs from: and to: above 0");
    }
    for (int64_t i = 0; i < count; ++i) {
      const double f = count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1);
      const double v = log_scale ? from * std::pow(to / from, f) : from + (to - from) * f;
      values.push_back(fmt::format("{:.6g}", v));
    }
    return values;
  }
  if (log_scale) at.fail(n["scale"], key + ".scale", "a log range needs count:");
  const double step = n["step"] ? at.number(n["step"], key + ".step") : 1.0;
  if (step <= 0) at.fail(n["step"], key + ".step", "expected a step above 0");
  if ((to - from) / step > 100000) at.fail(n, key, "more than 100000 values");
  const bool integers = from == std::floor(from) && step == std::floor(step);
  for (int64_t i = 0;; ++i) {
    const double v = from + static_cast<double>(i) * step;
    if (v > to + 1e-9 * step) break;
    values.push_back(integers ? fmt::format("{}", static_cast<int64_t>(v))
                              : fmt::format("{:.6g}", v));
  }
  if (values.empty()) at.fail(n, key, "the range is empty (from: is above to:)");
  return values;
}

GridAxis read_axis(const Located& at, const std::string& key, const YAML::Node& n) {
  GridAxis axis{key, {}};
  const std::string path = "grid." + key;
  if (n.IsSequence()) {
    for (const auto& v : n) axis.values.push_back(override_text(v));
  } else if (n.IsMap()) {
    axis.values = range_values(at, n, path);
  } else {
    at.fail(n, path, "expected a list of values or a range {from:, to:, count: | step:}");
  }
  if (axis.values.empty()) at.fail(n, path, "no values");
  return axis;
}

RandomKey read_random_key(const Located& at, const std::string& key, const YAML::Node& n) {
  const std::string path = "random.keys." + key;
  at.map(n, path);
  at.only_keys(n, path, {"uniform", "log_uniform", "integer", "choice"});
  if (n.size() != 1) at.fail(n, path, "expected one of uniform:, log_uniform:, integer:, choice:");
  const std::string kind = n.begin()->first.as<std::string>();
  const YAML::Node arg = n.begin()->second;
  RandomKey r;
  r.key = key;
  if (kind == "choice") {
    r.kind = RandomKey::Kind::kChoice;
    if (!arg.IsSequence() || arg.size() == 0) at.fail(arg, path + ".choice", "expected a list");
    for (const auto& v : arg) r.choices.push_back(override_text(v));
    return r;
  }
  if (!arg.IsSequence() || arg.size() != 2) {
    at.fail(arg, path + "." + kind, "expected [low, high]");
  }
  r.low = at.number(arg[0], path + "." + kind);
  r.high = at.number(arg[1], path + "." + kind);
  if (!(r.low < r.high)) at.fail(arg, path + "." + kind, "expected low < high");
  if (kind == "uniform") r.kind = RandomKey::Kind::kUniform;
  if (kind == "log_uniform") {
    r.kind = RandomKey::Kind::kLogUniform;
    if (r.low <= 0) at.fail(arg, path + "." + kind, "a log-uniform range needs low > 0");
  }
  if (kind == "integer") {
    r.kind = RandomKey::Kind::kInteger;
    at.integer(arg[0], path + ".integer");
    at.integer(arg[1], path + ".integer");
  }
  return r;
}

}  // namespace

std::vector<std::string> SweepFile::swept_keys() const {
  std::vector<std::string> keys;
  for (const GridAxis& a : grid) keys.push_back(a.key);
  for (const RandomKey& r : random.keys) keys.push_back(r.key);
  return keys;
}

std::string SweepFile::where(const std::string& key) const {
  const auto it = key_where.find(key);
  return it != key_where.end() ? it->second : file.string();
}

SweepFile parse_sweep_text(const std::string& yaml_text, const fs::path& file) {
  const Located at(file.string());
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(fmt::format("{}:{}:{}", file.string(), e.mark.line + 1, e.mark.column + 1),
                        "", fmt::format("YAML syntax error: {}", e.msg));
  }
  if (!root.IsMap()) {
    throw ScenarioError(file.string(), "", "a sweep file is a map (base:, grid:, figures: ...)");
  }
  const YAML::Node& croot = root;  // const: a lookup never adds a key
  SweepFile s;
  s.file = fs::absolute(file);
  const fs::path dir = s.file.parent_path();
  try {
    at.only_keys(
        croot, "",
        {"name", "base", "set", "grid", "random", "figures", "out", "finished_exit_codes"});
    s.name = croot["name"] ? at.text(croot["name"], "name") : file.stem().string();

    if (!croot["base"])
      at.fail(croot, "base", "missing: the base scenario (relative to this file)");
    s.base = (dir / at.text(croot["base"], "base")).lexically_normal();
    std::error_code no_throw;  // a name too long or unreadable is "no file", not an abort
    if (!fs::is_regular_file(s.base, no_throw)) {
      at.fail(croot["base"], "base", fmt::format("no scenario file at {}", s.base.string()));
    }

    if (const YAML::Node set = croot["set"]) {
      if (!set.IsMap()) at.fail(set, "set", "expected a map of key.path: value");
      for (const auto& kv : set) {
        const std::string key = kv.first.as<std::string>();
        check_key_path(at, kv.first, key);
        s.key_where[key] = at.where(kv.first);
        s.fixed.push_back(key + "=" + override_text(kv.second));
      }
    }
    if (const YAML::Node grid = croot["grid"]) {
      at.map(grid, "grid");
      for (const auto& kv : grid) {
        const std::string key = kv.first.as<std::string>();
        check_key_path(at, kv.first, key);
        s.key_where[key] = at.where(kv.first);
        s.grid.push_back(read_axis(at, key, kv.second));
      }
    }
    if (const YAML::Node random = croot["random"]) {
      at.map(random, "random");
      at.only_keys(random, "random", {"count", "seed", "keys"});
      if (!random["count"] || !random["keys"]) {
        at.fail(random, "random", "needs count: and keys:");
      }
      const int64_t count = at.integer(random["count"], "random.count");
      if (count < 1 || count > 1000000)
        at.fail(random["count"], "random.count", "expected 1 to 1e6");
      s.random.count = static_cast<int>(count);
      if (random["seed"]) {
        const int64_t seed = at.integer(random["seed"], "random.seed");
        if (seed < 0) at.fail(random["seed"], "random.seed", "expected 0 or more");
        s.random.seed = static_cast<uint64_t>(seed);
      }
      at.map(random["keys"], "random.keys");
      for (const auto& kv : random["keys"]) {
        const std::string key = kv.first.as<std::string>();
        check_key_path(at, kv.first, key);
        s.key_where[key] = at.where(kv.first);
        s.random.keys.push_back(read_random_key(at, key, kv.second));
      }
      if (s.random.keys.empty()) at.fail(random["keys"], "random.keys", "no keys");
    }
    std::set<std::string> seen;
    for (const std::string& k : s.swept_keys()) {
      if (!seen.insert(k).second) {
        throw ScenarioError(s.where(k), k, "swept twice (in grid: and random:)");
      }
    }
    if (s.grid.empty() && s.random.count == 0) {
      at.fail(croot, "grid", "nothing to sweep: give grid: and/or random:");
    }
    // The plan is built in memory: a bound on the runs keeps a typo (count: 100000 on three
    // keys) an error instead of an out-of-memory abort.
    double runs = s.random.count > 0 ? s.random.count : 1;
    for (const GridAxis& a : s.grid) runs *= static_cast<double>(a.values.size());
    if (runs > kMaxRuns) {
      throw ScenarioError(
          s.grid.empty() ? s.where(s.random.keys.front().key) : s.where(s.grid.front().key),
          s.grid.empty() ? "random.count" : "grid",
          fmt::format("{:.0f} runs; at most {} in one sweep", runs, kMaxRuns));
    }

    if (!croot["figures"]) at.fail(croot, "figures", "missing: name: metrics.json key path");
    at.map(croot["figures"], "figures");
    for (const auto& kv : croot["figures"]) {
      const std::string name = kv.first.as<std::string>();
      s.figures.push_back({name, at.text(kv.second, "figures." + name)});
    }
    if (s.figures.empty()) at.fail(croot["figures"], "figures", "no figures");

    // out: is relative to the sweep file (where it is wherever the sweep runs from); without
    // it, renders/sweeps/<name> of the current folder.
    s.out_dir = croot["out"] ? (dir / at.text(croot["out"], "out")).lexically_normal()
                             : fs::absolute(fs::path("renders/sweeps") / s.name);

    if (const YAML::Node codes = croot["finished_exit_codes"]) {
      if (!codes.IsSequence()) at.fail(codes, "finished_exit_codes", "expected a list of codes");
      s.finished_exit_codes.clear();
      for (const auto& c : codes) {
        s.finished_exit_codes.push_back(static_cast<int>(at.integer(c, "finished_exit_codes")));
      }
    }
  } catch (const YAML::Exception& e) {
    throw ScenarioError(fmt::format("{}:{}:{}", file.string(), e.mark.line + 1, e.mark.column + 1),
                        "", fmt::format("unreadable YAML: {}", e.msg));
  }
  return s;
}

SweepFile parse_sweep_file(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw ScenarioError(file.string(), "", "cannot open the sweep file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_sweep_text(text.str(), file);
}

bool looks_like_sweep_file(const fs::path& file) {
  try {
    const YAML::Node root = YAML::LoadFile(file.string());
    return root.IsMap() && root["base"] && !root["cell"];
  } catch (const YAML::Exception&) {
    return false;
  }
}

}  // namespace testbed::sweep
