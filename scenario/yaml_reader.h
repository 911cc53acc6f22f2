#pragma once
// Reads a YAML tree into a schema struct (one with visit()). Unknown keys, wrong types and
// failed checks throw ScenarioError naming file:line:column (or the --set override that put
// the value there) and the dotted key path.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "scenario/checks.h"
#include "scenario/scenario_error.h"

namespace testbed::scenario {

// Where each key path came from, for error messages: file:line:col or "--set k=v".
class SourceMap {
 public:
  explicit SourceMap(std::string file) : file_(std::move(file)) {}
  void add_override(const std::string& key_path, const std::string& text) {
    overrides_[key_path] = text;
  }
  std::string where(const std::string& key_path, const YAML::Mark& mark) const;
  void remember(const std::string& key_path, const YAML::Mark& mark) { marks_[key_path] = mark; }
  // Where a key path was read from (for cross-field checks after parsing).
  std::string where(const std::string& key_path) const;
  const std::string& file() const { return file_; }
  // A key given (in the file or by --set) at or below `prefix` ("world"): the most specific
  // one (a value rather than its section), if any.
  std::optional<std::string> given_key_under(const std::string& prefix) const {
    std::optional<std::string> found;
    const auto consider = [&](const std::string& k) {
      if ((k == prefix || k.rfind(prefix + ".", 0) == 0) && (!found || k.size() > found->size())) {
        found = k;
      }
    };
    for (const auto& [k, mark] : marks_) consider(k);
    for (const auto& [k, text] : overrides_) consider(k);
    return found;
  }

 private:
  std::string file_;
  std::map<std::string, std::string> overrides_;
  std::map<std::string, YAML::Mark> marks_;
};

template <class T, class = void>
struct has_visit : std::false_type {};
template <class T>
struct has_visit<T, std::void_t<decltype(&T::template visit<int>)>> : std::true_type {};

class YamlReader {
 public:
  YamlReader(const YAML::Node& map, std::string path, SourceMap& sources);

  template <class T>
  void field(const char* key, T& value, checks::Check<T> check = {});

  // Throws for the first key of the map that no field() asked for.
  void finish() const;

 private:
  std::string child_path(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& key_path, const YAML::Node& node,
                         const std::string& message) const;
  template <class T>
  T scalar(const std::string& key_path, const YAML::Node& node, const char* expected) const;

  void read(const std::string& p, const YAML::Node& n, double& v) const;
  void read(const std::string& p, const YAML::Node& n, int& v) const;
  void read(const std::string& p, const YAML::Node& n, int64_t& v) const;
  void read(const std::string& p, const YAML::Node& n, bool& v) const;
  void read(const std::string& p, const YAML::Node& n, std::string& v) const;
  void read(const std::string& p, const YAML::Node& n, std::vector<double>& v) const;
  void read(const std::string& p, const YAML::Node& n, std::vector<std::string>& v) const;

  YAML::Node map_;
  std::string path_;
  SourceMap& sources_;
  std::set<std::string> asked_;
};

template <class T>
void YamlReader::field(const char* key, T& value, checks::Check<T> check) {
  asked_.insert(key);
  const YAML::Node& const_map = map_;
  const YAML::Node node = const_map[key];
  if (!node.IsDefined() || node.IsNull()) return;  // keep the C++ default
  const std::string key_path = child_path(key);
  sources_.remember(key_path, node.Mark());
  if constexpr (has_visit<T>::value) {
    if (!node.IsMap()) fail(key_path, node, "expected a section (a map of keys)");
    YamlReader child(node, key_path, sources_);
    value.visit(child);
    child.finish();
  } else {
    read(key_path, node, value);
  }
  if (check) {
    const std::string problem = check(value);
    if (!problem.empty()) fail(key_path, node, problem);
  }
}

}  // namespace testbed::scenario
