#pragma once
// Writes a schema struct as YAML, every field included (the resolved scenario of a run).
//
// Written by hand rather than through YAML::Emitter, for speed: the emitter runs every plain
// scalar through yaml-cpp's regex engine to decide whether it needs quotes (82 % of the 14 M
// instructions a resolved scenario took, ~2.6 ms of a 70 ms headless run). Here the keys are the
// schema's identifiers and the numbers come from fmt, which never need quotes, and strings are
// always double-quoted as before: only a string with more than printable ASCII goes to yaml-cpp,
// for its escapes. The text is the emitter's, byte for byte (tests/scenario/yaml_writer_test.cc
// holds the two side by side on every shipped scenario).
#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "scenario/checks.h"
#include "scenario/yaml_reader.h"

namespace testbed::scenario {

// YAML text of a key and of a string value as YAML::Emitter writes them (a key plain if it can
// be, a value double-quoted).
void append_yaml_key(std::string& out, const char* key);
void append_yaml_string(std::string& out, const std::string& value);

class YamlWriter {
 public:
  explicit YamlWriter(std::string& out) : out_(out) {}

  template <class T>
  void field(const char* key, T& value, checks::Check<T> = {}) {
    if constexpr (is_optional_section<T>::value) {
      if (!value) return;  // an absent step stays absent
      begin_key(key);
      write_map(*value);
    } else {
      begin_key(key);
      write_value(value);
    }
  }

  // The name, then the chosen alternative's section (none for one without keys).
  template <class Variant>
  void choice(const char* key, std::string& name, Variant& sections) {
    field(key, name);
    std::visit(
        [&](auto& section) {
          using S = std::decay_t<decltype(section)>;
          if (!has_section<S>()) return;
          begin_key(S::kName);
          write_map(section);
        },
        sections);
  }

  // A top level with nothing in it reads "{}", as the emitter writes it.
  template <class T>
  void write_top_level(T& value) {
    value.visit(*this);
    if (out_.empty()) out_ += "{}\n";
  }

 private:
  // A block map's key at its column; the first key of a sequence item follows its "- ".
  void begin_key(const char* key) {
    if (item_pending_) {
      item_pending_ = false;
    } else {
      out_.append(static_cast<size_t>(indent_), ' ');
    }
    append_yaml_key(out_, key);
    out_ += ':';
  }

  template <class T>
  void write_map(T& section) {
    const size_t header_end = out_.size();
    out_ += '\n';
    indent_ += 2;
    section.visit(*this);
    indent_ -= 2;
    if (out_.size() == header_end + 1) {  // an empty map, on a line of its own
      out_.append(static_cast<size_t>(indent_ + 2), ' ');
      out_ += "{}\n";
    }
  }

  template <class T>
  void write_value(T& value) {
    if constexpr (is_section_list<T>::value) {
      if (value.empty()) {  // on a line of its own, as the emitter writes it
        out_ += '\n';
        out_.append(static_cast<size_t>(indent_ + 2), ' ');
        out_ += "[]\n";
        return;
      }
      out_ += '\n';
      const int key_column = indent_;
      for (auto& item : value) {
        out_.append(static_cast<size_t>(key_column + 2), ' ');
        out_ += "- ";
        indent_ = key_column + 4;
        item_pending_ = true;
        item.visit(*this);
        if (item_pending_) out_ += "{}\n";  // nothing written: an empty map
        item_pending_ = false;
      }
      indent_ = key_column;
    } else if constexpr (has_visit<T>::value) {
      write_map(value);
    } else {
      out_ += ' ';
      write_scalar(value);
      out_ += '\n';
    }
  }

  // Shortest text that reads back to the same double: the resolved file is exact.
  void write_scalar(double v) { fmt::format_to(std::back_inserter(out_), "{}", v); }
  void write_scalar(int v) { fmt::format_to(std::back_inserter(out_), "{}", v); }
  void write_scalar(int64_t v) { fmt::format_to(std::back_inserter(out_), "{}", v); }
  void write_scalar(bool v) { out_ += v ? "true" : "false"; }
  void write_scalar(const std::string& v) { append_yaml_string(out_, v); }
  template <class Item>
  void write_scalar(const std::vector<Item>& v) {
    out_ += '[';
    for (size_t i = 0; i < v.size(); ++i) {
      if (i > 0) out_ += ", ";
      write_scalar(v[i]);
    }
    out_ += ']';
  }

  std::string& out_;
  int indent_ = 0;             // column of the current map's keys
  bool item_pending_ = false;  // "- " written, its map's first key not yet
};

template <class T>
std::string to_yaml(T value) {
  std::string out;
  YamlWriter writer(out);
  writer.write_top_level(value);
  return out;
}

}  // namespace testbed::scenario
