#pragma once
// A choice between sections: a name key (`backend: ur`) says which one of a std::variant's
// alternatives applies, and only that alternative's section (`ur: {...}`) is read; a section of
// another alternative is an error naming both keys. Each alternative names itself (kName: the
// name's value and its section's key) and lists its keys in visit(); one without keys has no
// section (`backend: sim`). The visitors (reader, writer, JSON Schema) implement
// choice(key, name, variant) with these helpers.
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "scenario/checks.h"

namespace testbed::scenario {

// Whether a section lists any key.
struct KeyCounter {
  int keys = 0;
  template <class T>
  void field(const char*, T&, checks::Check<T> = {}) {
    ++keys;
  }
  template <class Variant>
  void choice(const char*, std::string&, Variant&) {
    ++keys;
  }
};

template <class T>
bool has_section() {
  T defaults;
  KeyCounter counter;
  defaults.visit(counter);
  return counter.keys > 0;
}

template <class Variant>
struct Choices;

template <class... Ts>
struct Choices<std::variant<Ts...>> {
  using Variant = std::variant<Ts...>;
  static std::vector<std::string> names() { return {Ts::kName...}; }
  static std::string name_of(const Variant& v) {
    return std::visit([](const auto& s) { return std::string(std::decay_t<decltype(s)>::kName); },
                      v);
  }
  // Holds the alternative called `name`: its defaults, unless it is held already. False (and v
  // unchanged) when no alternative has that name.
  static bool select(Variant& v, std::string_view name) {
    if (name_of(v) == name) return true;
    return ((name == Ts::kName ? (v.template emplace<Ts>(), true) : false) || ...);
  }
  // f(std::type_identity<T>{}) for each alternative T, in order.
  template <class F>
  static void for_each(F&& f) {
    (f(std::type_identity<Ts>{}), ...);
  }
};

}  // namespace testbed::scenario
