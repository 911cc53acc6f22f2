// The scenario schema: defaults, round trip of the resolved file, and every kind of bad input
// named by file:line:column (or the --set override) and key path.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scenario/loader.h"
#include "scenario/yaml_writer.h"

namespace testbed::scenario {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scenario(yaml, "s.yaml", overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Scenario, EmptyFileGivesTheDefaults) {
  const Scenario s = parse_scenario("", "s.yaml").scenario;
  EXPECT_EQ(s.cell, "ur5_draw");
  EXPECT_DOUBLE_EQ(s.control.rate_hz, 125.0);
  EXPECT_DOUBLE_EQ(s.task.square.side_m, 0.05);
  EXPECT_EQ(s.outputs.render.cameras, (std::vector<std::string>{"overview", "tool_closeup"}));
}

TEST(Scenario, ValuesOverrideDefaultsAndTheRestStays) {
  const Scenario s =
      parse_scenario("control:\n  rate_hz: 250\ntask:\n  square: {side_m: 0.03}\n", "s.yaml")
          .scenario;
  EXPECT_DOUBLE_EQ(s.control.rate_hz, 250.0);
  EXPECT_DOUBLE_EQ(s.task.square.side_m, 0.03);
  EXPECT_DOUBLE_EQ(s.task.square.draw_speed_m_s, 0.02);
}

TEST(Scenario, ResolvedYamlReadsBackToTheSameScenario) {
  Scenario s =
      parse_scenario("name: x\nseed: 7\ntool: {tip_offset_m: [0, 0.001, 0.1234567891]}\n", "s.yaml")
          .scenario;
  const std::string resolved = to_yaml(s);
  const Scenario again = parse_scenario(resolved, "resolved.yaml").scenario;
  EXPECT_EQ(to_yaml(again), resolved);
  EXPECT_EQ(again.seed, 7);
  EXPECT_EQ(again.tool.tip_offset_m[2], 0.1234567891);  // exact: shortest round-trip text
  EXPECT_THAT(resolved, HasSubstr("rate_hz: 125"));     // defaults are written too
}

TEST(Scenario, UnknownKeyNamesFileLineColumnAndKeyPath) {
  EXPECT_THAT(error_of("name: a\ncontrol:\n  rate_hz: 100\n  rate_hzz: 5\n"),
              HasSubstr("s.yaml:4:3: control.rate_hzz: unknown key 'rate_hzz'"));
  EXPECT_THAT(error_of("bogus: 1\n"), HasSubstr("s.yaml:1:1: bogus: unknown key"));
}

TEST(Scenario, WrongTypeIsNamed) {
  EXPECT_THAT(error_of("control:\n  rate_hz: fast\n"),
              HasSubstr("s.yaml:2:12: control.rate_hz: expected a number, got 'fast'"));
  EXPECT_THAT(error_of("control: 5\n"), HasSubstr("control: expected a section"));
  EXPECT_THAT(error_of("tool:\n  tip_offset_m: 0.1\n"),
              HasSubstr("tool.tip_offset_m: expected a list of numbers"));
  EXPECT_THAT(error_of("outputs:\n  log_every_n_cycles: 1.5\n"),
              HasSubstr("outputs.log_every_n_cycles: expected an integer, got '1.5'"));
  EXPECT_THAT(error_of("outputs:\n  render: {enabled: maybe}\n"),
              HasSubstr("outputs.render.enabled: expected true or false"));
  EXPECT_THAT(error_of("tool:\n  tip_offset_m: [0, x, 0.1]\n"),
              HasSubstr("s.yaml:2:21: tool.tip_offset_m[1]: expected a number, got 'x'"));
}

TEST(Scenario, OutOfRangeAndBadChoicesAreNamed) {
  EXPECT_THAT(error_of("control:\n  rate_hz: -5\n"),
              HasSubstr("s.yaml:2:12: control.rate_hz: must be in [1, 2000], got -5"));
  EXPECT_THAT(error_of("cell: ur10\n"), HasSubstr("cell: 'ur10' is not one of: ur5_draw"));
  EXPECT_THAT(error_of("tool: {tip_offset_m: [0, 0]}\n"),
              HasSubstr("tool.tip_offset_m: needs 3 numbers, got 2"));
  EXPECT_THAT(error_of("control: {rate_hz: .nan}\n"), HasSubstr("expected a finite number"));
}

TEST(Scenario, CrossFieldChecksNameTheLine) {
  EXPECT_THAT(error_of("tool: {travel_m: 0.004}\ntask:\n  square:\n    compression_m: 0.005\n"),
              HasSubstr("s.yaml:4:20: task.square.compression_m: 0.005 m is more than the "
                        "tool's travel"));
  EXPECT_THAT(error_of("task: {home_q_rad: [0, 1]}\n"),
              HasSubstr("task.home_q_rad: needs 6 joint angles, got 2"));
  EXPECT_THAT(error_of("tool: {tip_offset_m: [0, 0, -0.1]}\n"),
              HasSubstr("tool.tip_offset_m: the tip must be in front of the flange"));
  EXPECT_THAT(error_of("physics: {timestep_s: 0.005}\ncontrol: {rate_hz: 500}\n"),
              HasSubstr("control.rate_hz: 500 Hz is faster than the physics rate (200 Hz)"));
}

TEST(Scenario, YamlSyntaxErrorHasItsPosition) {
  EXPECT_THAT(error_of("name: a\ncontrol: {rate_hz: 5\n"), HasSubstr("s.yaml:3:1: YAML syntax"));
  EXPECT_THAT(error_of("- a\n- b\n"), HasSubstr("a scenario is a map of sections"));
}

TEST(Scenario, MissingFileIsNamed) {
  try {
    load_scenario("/nonexistent/dir/x.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/dir/x.yaml: cannot open the scenario file"));
  }
}

TEST(Scenario, SetOverridesAreAppliedAndCheckedLikeFileValues) {
  const Scenario s = parse_scenario("control: {rate_hz: 125}\n", "s.yaml",
                                    {"control.rate_hz=250", "task.square.side_m=0.02",
                                     "outputs.render.cameras=[a]"})
                         .scenario;
  EXPECT_DOUBLE_EQ(s.control.rate_hz, 250.0);
  EXPECT_DOUBLE_EQ(s.task.square.side_m, 0.02);
  EXPECT_EQ(s.outputs.render.cameras, std::vector<std::string>{"a"});

  EXPECT_THAT(
      error_of("", {"control.rate_hz=abc"}),
      HasSubstr("--set control.rate_hz=abc: control.rate_hz: expected a number, got 'abc'"));
  EXPECT_THAT(error_of("", {"control.bogus=1"}),
              HasSubstr("--set control.bogus=1: control.bogus: unknown key"));
  EXPECT_THAT(error_of("", {"control.rate_hz"}),
              HasSubstr("--set control.rate_hz: expected key.path=value"));
  EXPECT_THAT(error_of("name: a\n", {"name.x=1"}), HasSubstr("'name' is not a section"));
  EXPECT_THAT(error_of("", {"control..rate_hz=1"}), HasSubstr("empty key"));
  EXPECT_THAT(error_of("", {"control.rate_hz=[1"}), HasSubstr("value is not valid YAML"));
}

// Issue 27, item 10: a fault inside a --set flow value used to be reported at the scenario's
// line 1 (the mark is in the argument's text); it names the --set argument and its column.
TEST(Scenario, AFaultInsideASetFlowValueNamesTheArgumentAndItsColumn) {
  // The flow list never ends: the parser's mark is its '[' (column 24 of the argument).
  const std::string unclosed = error_of("", {"outputs.render.cameras=[overview"});
  EXPECT_THAT(unclosed, HasSubstr("--set outputs.render.cameras=[overview (column 24): "
                                  "outputs.render.cameras: value is not valid YAML"));
  EXPECT_THAT(unclosed, Not(HasSubstr("s.yaml")));
  // The list's second item is a map, not a camera name: "{" is at column 35.
  const std::string item = error_of("", {"outputs.render.cameras=[overview, {a: 1}]"});
  EXPECT_THAT(item, HasSubstr("--set outputs.render.cameras=[overview, {a: 1}] (column 35): "
                              "outputs.render.cameras[1]: expected a string"));
  EXPECT_THAT(item, Not(HasSubstr("s.yaml")));
  // A bad value and an unknown key inside a flow map: their own columns and key paths.
  EXPECT_THAT(error_of("", {"outputs.render={fps: x}"}),
              HasSubstr("--set outputs.render={fps: x} (column 22): outputs.render.fps: "
                        "expected a number, got 'x'"));
  EXPECT_THAT(error_of("", {"outputs.render={bogus: 1}"}),
              HasSubstr("--set outputs.render={bogus: 1} (column 17): outputs.render.bogus: "
                        "unknown key"));
  // The same fault in the file is still at its file:line:column.
  EXPECT_THAT(error_of("outputs:\n  render: {cameras: [overview, {a: 1}]}\n"),
              HasSubstr("s.yaml:2:32: outputs.render.cameras[1]: expected a string"));
}

TEST(Scenario, TheShippedScenariosLoad) {
  for (const char* f : {"demo.yaml", "irb120_hold.yaml"}) {
    SCOPED_TRACE(f);
    EXPECT_NO_THROW(load_scenario(std::string(TESTBED_SOURCE_DIR) + "/scenarios/" + f));
  }
}

}  // namespace
}  // namespace testbed::scenario

namespace testbed::scenario {
namespace {

// Found by the scenario fuzzer: a map whose key is a list crashed the unknown-key check.
TEST(Scenario, AKeyThatIsNotAPlainNameIsAnError) {
  EXPECT_THAT(error_of("tool: {[0, x, 0.1]}\n"),
              HasSubstr("s.yaml:1:8: tool: a key must be a plain name"));
}

}  // namespace
}  // namespace testbed::scenario
