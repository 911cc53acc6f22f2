#pragma once
// Reads a YAML tree into a schema struct (one with visit()). Unknown keys, wrong types and
// failed checks throw ScenarioError naming file:line:column (or the --set override that put
// the value there) and the dotted key path.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "scenario/checks.h"
#include "scenario/choice.h"
#include "scenario/scenario_error.h"

namespace testbed::scenario {

// Where in a --set argument ("k=v") a node of its value is: "--set k=v (column N)", N counted
// in the argument, for a fault inside a flow value ("k=[a, {b: 1}]"); "--set k=v" when the mark
// says nothing (null, or a later line of a multi-line value).
std::string override_where(const std::string& text, const YAML::Mark& mark);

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

// A section with a shorthand (`move_to: jig` for `move_to: {sensor: jig}`): T::kShorthand names
// the field a value that is not a map fills.
template <class T, class = void>
struct has_shorthand : std::false_type {};
template <class T>
struct has_shorthand<T, std::void_t<decltype(T::kShorthand)>> : std::true_type {};

template <class T>
struct is_optional_section : std::false_type {};
template <class T>
struct is_optional_section<std::optional<T>> : has_visit<T> {};

template <class T>
struct is_section_list : std::false_type {};
template <class T>
struct is_section_list<std::vector<T>> : has_visit<T> {};

// The keys a section's visit() lists, in order.
struct KeyLister {
  std::vector<std::string> keys;
  template <class T>
  void field(const char* key, T&, checks::Check<T> = {}) {
    keys.emplace_back(key);
  }
  template <class Variant>
  void choice(const char* key, std::string&, Variant&) {
    keys.emplace_back(key);
    Choices<Variant>::for_each([&]<class S>(std::type_identity<S>) {
      if (has_section<S>()) keys.emplace_back(S::kName);
    });
  }
};

class YamlReader {
 public:
  YamlReader(const YAML::Node& map, std::string path, SourceMap& sources);

  template <class T>
  void field(const char* key, T& value, checks::Check<T> check = {});
  // The name at `key` (read first, wherever it is in the map), then the chosen alternative's
  // section; a section of another alternative is an error naming both keys.
  template <class Variant>
  void choice(const char* key, std::string& name, Variant& sections);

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
  template <class T>
  void read_section(const std::string& key_path, const YAML::Node& node, T& value) const;
  // A list of sections (a program's steps): each item a map, or a key alone (`- approach`,
  // that section with its defaults).
  template <class T>
  void read_list(const std::string& key_path, const YAML::Node& node, std::vector<T>& value) const;

  YAML::Node map_;
  std::string path_;
  SourceMap& sources_;
  std::set<std::string> asked_;
};

template <class T>
void YamlReader::read_section(const std::string& key_path, const YAML::Node& node, T& value) const {
  if (node.IsNull()) return;  // an optional section given without keys: its defaults
  // A fresh node for the shorthand: assigning to a YAML::Node writes through to what it refers to.
  YAML::Node shorthand(YAML::NodeType::Map);
  if (!node.IsMap()) {
    if constexpr (has_shorthand<T>::value) {
      shorthand[T::kShorthand] = node;
    } else {
      fail(key_path, node, "expected a section (a map of keys)");
    }
  }
  YamlReader child(node.IsMap() ? node : shorthand, key_path, sources_);
  value.visit(child);
  child.finish();
}

template <class T>
void YamlReader::read_list(const std::string& key_path, const YAML::Node& node,
                           std::vector<T>& value) const {
  if (!node.IsSequence()) fail(key_path, node, "expected a list");
  value.clear();
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string item_path = fmt::format("{}[{}]", key_path, i);
    const YAML::Node item = node[i];
    sources_.remember(item_path, item.Mark());
    T element;
    if (item.IsScalar()) {
      KeyLister lister;
      element.visit(lister);
      const std::string key = item.Scalar();
      if (std::find(lister.keys.begin(), lister.keys.end(), key) == lister.keys.end()) {
        fail(item_path, item,
             fmt::format("unknown key '{}' (known here: {})", key, fmt::join(lister.keys, ", ")));
      }
      YAML::Node map(YAML::NodeType::Map);
      map[key] = YAML::Node(YAML::NodeType::Null);
      sources_.remember(item_path + "." + key, item.Mark());
      YamlReader child(map, item_path, sources_);
      element.visit(child);
      child.finish();
    } else {
      read_section(item_path, item, element);
    }
    value.push_back(std::move(element));
  }
}

template <class T>
void YamlReader::field(const char* key, T& value, checks::Check<T> check) {
  asked_.insert(key);
  const YAML::Node& const_map = map_;
  const YAML::Node node = const_map[key];
  const std::string key_path = child_path(key);
  if constexpr (is_optional_section<T>::value) {
    // Present (even as `key:` alone) or absent: a step of a program.
    if (!node.IsDefined()) return;
    sources_.remember(key_path, node.Mark());
    value.emplace();
    read_section(key_path, node, *value);
    if (check) {
      const std::string problem = check(value);
      if (!problem.empty()) fail(key_path, node, problem);
    }
  } else {
    if (!node.IsDefined() || node.IsNull()) return;  // keep the C++ default
    sources_.remember(key_path, node.Mark());
    if constexpr (has_visit<T>::value) {
      read_section(key_path, node, value);
    } else if constexpr (is_section_list<T>::value) {
      read_list(key_path, node, value);
    } else {
      read(key_path, node, value);
    }
    if (check) {
      const std::string problem = check(value);
      if (!problem.empty()) fail(key_path, node, problem);
    }
  }
}

template <class Variant>
void YamlReader::choice(const char* key, std::string& name, Variant& sections) {
  using C = Choices<Variant>;
  field(key, name, checks::one_of(C::names()));
  C::select(sections, name);
  const std::string name_path = child_path(key);
  C::for_each([&]<class S>(std::type_identity<S>) {
    if (!has_section<S>()) return;
    asked_.insert(S::kName);
    const YAML::Node& const_map = map_;
    const YAML::Node node = const_map[S::kName];
    if (!node.IsDefined()) return;
    const std::string path = child_path(S::kName);
    if (name != S::kName) {
      const YAML::Node given = const_map[key];
      // A section made by --set (a.b.ur.host=...) has no place in the file: name the override.
      const auto inside = sources_.given_key_under(path);
      const std::string where = node.Mark().is_null() && inside ? sources_.where(*inside)
                                                                : sources_.where(path, node.Mark());
      throw ScenarioError(
          where, path,
          fmt::format("a section for {} '{}', but {} is '{}' ({}): remove the section, or set "
                      "{}: {}",
                      key, S::kName, name_path, name,
                      given.IsDefined() ? sources_.where(name_path, given.Mark()) : "the default",
                      name_path, S::kName));
    }
    sources_.remember(path, node.Mark());
    read_section(path, node, std::get<S>(sections));
  });
}

}  // namespace testbed::scenario
