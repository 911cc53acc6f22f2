// The hand-written YAML writer (scenario/yaml_writer.h) against yaml-cpp's YAML::Emitter, which
// it replaced for speed: the emitter's text for every shipped scenario, for strings that need
// escapes, and for empty maps and lists, byte for byte; and what is written reads back.
#include <yaml-cpp/yaml.h>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "scenario/loader.h"
#include "scenario/yaml_writer.h"

namespace testbed::scenario {
namespace {

// The writer as it was, through YAML::Emitter: the reference.
class EmitterWriter {
 public:
  explicit EmitterWriter(YAML::Emitter& out) : out_(out) {}

  template <class T>
  void field(const char* key, T& value, checks::Check<T> = {}) {
    if constexpr (is_optional_section<T>::value) {
      if (!value) return;
      out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
      value->visit(*this);
      out_ << YAML::EndMap;
    } else {
      out_ << YAML::Key << key << YAML::Value;
      if constexpr (is_section_list<T>::value) {
        out_ << YAML::BeginSeq;
        for (auto& item : value) {
          out_ << YAML::BeginMap;
          item.visit(*this);
          out_ << YAML::EndMap;
        }
        out_ << YAML::EndSeq;
      } else if constexpr (has_visit<T>::value) {
        out_ << YAML::BeginMap;
        value.visit(*this);
        out_ << YAML::EndMap;
      } else {
        write(value);
      }
    }
  }
  template <class Variant>
  void choice(const char* key, std::string& name, Variant& sections) {
    field(key, name);
    std::visit(
        [&](auto& section) {
          using S = std::decay_t<decltype(section)>;
          if (!has_section<S>()) return;
          out_ << YAML::Key << S::kName << YAML::Value << YAML::BeginMap;
          section.visit(*this);
          out_ << YAML::EndMap;
        },
        sections);
  }

 private:
  void write(double v) { out_ << fmt::format("{}", v); }
  void write(int v) { out_ << v; }
  void write(int64_t v) { out_ << v; }
  void write(bool v) { out_ << (v ? "true" : "false"); }
  void write(const std::string& v) { out_ << YAML::DoubleQuoted << v; }
  void write(const std::vector<double>& v) {
    out_ << YAML::Flow << YAML::BeginSeq;
    for (double x : v) write(x);
    out_ << YAML::EndSeq;
  }
  void write(const std::vector<std::string>& v) {
    out_ << YAML::Flow << YAML::BeginSeq;
    for (const auto& x : v) write(x);
    out_ << YAML::EndSeq;
  }

  YAML::Emitter& out_;
};

template <class T>
std::string emitter_yaml(T value) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  EmitterWriter writer(out);
  value.visit(writer);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

TEST(YamlWriter, WritesTheEmittersTextForEveryShippedScenario) {
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(TESTBED_SOURCE_DIR) / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().filename().string());
    const Scenario s = load_scenario(entry.path(), {}).scenario;
    EXPECT_EQ(to_yaml(s), emitter_yaml(s));
    ++compared;
  }
  EXPECT_GE(compared, 15);
  // The defaults, with empty lists and a program's sequence of steps.
  EXPECT_EQ(to_yaml(Scenario{}), emitter_yaml(Scenario{}));
  EXPECT_EQ(to_yaml(DevicesConfig{}), emitter_yaml(DevicesConfig{}));
}

TEST(YamlWriter, StringsThatNeedEscapesAreTheEmittersAndReadBack) {
  const std::vector<std::string> names = {"plain",
                                          "",
                                          "with \"quotes\"",
                                          "back\\slash",
                                          "new\nline\ttab",
                                          "bell\a and \x1f",
                                          "caf\xc3\xa9",
                                          "C1 \xc2\x85 and nbsp \xc2\xa0",
                                          "\xef\xbb\xbf"
                                          "bom",
                                          "bad utf-8 \xff\xfe",
                                          "# not a comment",
                                          "key: value",
                                          "- dash",
                                          "null",
                                          "  spaces  ",
                                          "true"};
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    Scenario s;
    s.name = "x" + name;  // a name must not be empty
    s.model = name;
    s.outputs.render.cameras = {name + "c", "overview"};
    const std::string ours = to_yaml(s);
    EXPECT_EQ(ours, emitter_yaml(s));
    if (name.find('\xff') != std::string::npos) continue;  // invalid UTF-8 reads back as U+FFFD
    const Scenario again = parse_scenario(ours, "resolved.yaml").scenario;
    EXPECT_EQ(again.name, s.name);
    EXPECT_EQ(again.model, name);
    EXPECT_EQ(again.outputs.render.cameras, s.outputs.render.cameras);
  }
}

}  // namespace
}  // namespace testbed::scenario
