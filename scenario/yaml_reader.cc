#include "scenario/yaml_reader.h"

#include <fmt/format.h>

namespace testbed::scenario {

std::string override_where(const std::string& text, const YAML::Mark& mark) {
  const auto eq = text.find('=');
  if (mark.is_null() || mark.line != 0 || eq == std::string::npos) return "--set " + text;
  return fmt::format("--set {} (column {})", text, eq + 1 + mark.column + 1);
}

std::string SourceMap::where(const std::string& key_path, const YAML::Mark& mark) const {
  // A value set on the command line has no position in the file: name the override instead
  // (the most specific one, when one --set is inside another's value), and for a key or an
  // item inside its flow value ("a.b[1]", "a.b.c" under --set a.b={c: ...}) the column there:
  // the mark is in the argument's text, not in the file.
  const std::string* found_path = nullptr;
  const std::string* found_text = nullptr;
  for (const auto& [path, text] : overrides_) {
    const bool inside = key_path.starts_with(path + ".") || key_path.starts_with(path + "[");
    if ((key_path == path || inside) && (!found_path || path.size() > found_path->size())) {
      found_path = &path;
      found_text = &text;
    }
  }
  if (found_path) {
    return key_path == *found_path ? "--set " + *found_text : override_where(*found_text, mark);
  }
  if (mark.is_null()) return file_;
  return fmt::format("{}:{}:{}", file_, mark.line + 1, mark.column + 1);
}

std::string SourceMap::where(const std::string& key_path) const {
  const auto it = marks_.find(key_path);
  return where(key_path, it == marks_.end() ? YAML::Mark::null_mark() : it->second);
}

YamlReader::YamlReader(const YAML::Node& map, std::string path, SourceMap& sources)
    : map_(map), path_(std::move(path)), sources_(sources) {}

void YamlReader::fail(const std::string& key_path, const YAML::Node& node,
                      const std::string& message) const {
  throw ScenarioError(sources_.where(key_path, node.Mark()), key_path, message);
}

void YamlReader::finish() const {
  for (const auto& kv : map_) {
    if (!kv.first.IsScalar()) {
      throw ScenarioError(sources_.where(path_, kv.first.Mark()), path_,
                          "a key must be a plain name, not a list or a map");
    }
    const std::string key = kv.first.Scalar();
    if (!asked_.contains(key)) {
      std::string known;
      for (const auto& k : asked_) known += (known.empty() ? "" : ", ") + k;
      throw ScenarioError(sources_.where(child_path(key.c_str()), kv.first.Mark()),
                          child_path(key.c_str()),
                          fmt::format("unknown key '{}' (known here: {})", key, known));
    }
  }
}

template <class T>
T YamlReader::scalar(const std::string& key_path, const YAML::Node& node,
                     const char* expected) const {
  if (!node.IsScalar()) fail(key_path, node, fmt::format("expected {}", expected));
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    fail(key_path, node, fmt::format("expected {}, got '{}'", expected, node.Scalar()));
  }
}

void YamlReader::read(const std::string& p, const YAML::Node& n, double& v) const {
  v = scalar<double>(p, n, "a number");
  if (!std::isfinite(v)) fail(p, n, fmt::format("expected a finite number, got '{}'", n.Scalar()));
}
void YamlReader::read(const std::string& p, const YAML::Node& n, int& v) const {
  v = scalar<int>(p, n, "an integer");
}
void YamlReader::read(const std::string& p, const YAML::Node& n, int64_t& v) const {
  v = scalar<int64_t>(p, n, "an integer");
}
void YamlReader::read(const std::string& p, const YAML::Node& n, bool& v) const {
  v = scalar<bool>(p, n, "true or false");
}
void YamlReader::read(const std::string& p, const YAML::Node& n, std::string& v) const {
  v = scalar<std::string>(p, n, "a string");
}
void YamlReader::read(const std::string& p, const YAML::Node& n, std::vector<double>& v) const {
  if (!n.IsSequence()) fail(p, n, "expected a list of numbers, e.g. [0.1, 0.2]");
  v.clear();
  for (size_t i = 0; i < n.size(); ++i) {
    double x = 0.0;
    read(fmt::format("{}[{}]", p, i), n[i], x);
    v.push_back(x);
  }
}
void YamlReader::read(const std::string& p, const YAML::Node& n,
                      std::vector<std::string>& v) const {
  if (!n.IsSequence()) fail(p, n, "expected a list of strings, e.g. [a, b]");
  v.clear();
  for (size_t i = 0; i < n.size(); ++i) {
    std::string x;
    read(fmt::format("{}[{}]", p, i), n[i], x);
    v.push_back(x);
  }
}

}  // namespace testbed::scenario
