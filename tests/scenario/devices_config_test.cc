// A device's settings are its chosen backend's section: only that section is read (wherever
// `backend:` is in the map), a section of another backend is an error naming both keys and where
// each was given, the resolved file holds the chosen section alone, and the JSON Schema still
// describes every backend's keys.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "scenario/json_schema.h"
#include "scenario/loader.h"
#include "scenario/yaml_writer.h"

namespace testbed::scenario {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string device_error_of(const std::string& yaml,
                            const std::vector<std::string>& overrides = {}) {
  try {
    parse_scenario(yaml, "s.yaml", overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DevicesConfig, ASectionOfABackendNotChosenNamesBothKeys) {
  // The backend left at its default.
  EXPECT_EQ(device_error_of("devices:\n  arm:\n    ur: {host: 10.0.0.1}\n"),
            "s.yaml:3:9: devices.arm.ur: a section for backend 'ur', but devices.arm.backend is "
            "'sim' (the default): remove the section, or set devices.arm.backend: ur");
  // Given after the section: still known before the section is read.
  EXPECT_THAT(
      device_error_of("devices:\n  plate:\n    serial: {port: /dev/ttyACM0}\n    backend: mock\n"),
      HasSubstr("s.yaml:3:13: devices.plate.serial: a section for backend 'serial', but "
                "devices.plate.backend is 'mock' (s.yaml:4:14)"));
  // A section alone, without keys, is one too.
  EXPECT_THAT(device_error_of("devices:\n  arm:\n    backend: mock\n    abb:\n"),
              HasSubstr("devices.arm.abb: a section for backend 'abb', but devices.arm.backend is "
                        "'mock'"));
  // Made by --set: the override is named.
  EXPECT_THAT(device_error_of("", {"devices.arm.ur.host=10.0.0.1"}),
              HasSubstr("--set devices.arm.ur.host=10.0.0.1: devices.arm.ur: a section for "
                        "backend 'ur', but devices.arm.backend is 'sim'"));
}

TEST(DevicesConfig, TheChosenSectionIsReadAndCheckedWhereverTheBackendIs) {
  const Scenario s =
      parse_scenario(
          "devices:\n  arm:\n    ur: {host: 10.0.0.1, rtde_port: 30010}\n    backend: ur\n",
          "s.yaml")
          .scenario;
  ASSERT_EQ(s.devices.arm.backend, "ur");
  EXPECT_EQ(s.devices.arm.section<hal::ur::UrConfig>().host, "10.0.0.1");
  EXPECT_EQ(s.devices.arm.section<hal::ur::UrConfig>().rtde_port, 30010);
  EXPECT_EQ(s.devices.arm.section<hal::ur::UrConfig>().script_port, 30002);  // its default
  EXPECT_THAT(device_error_of("devices:\n  arm: {backend: ur, ur: {rtde_port: 0}}\n"),
              HasSubstr("s.yaml:2:38: devices.arm.ur.rtde_port: must be in [1, 65535], got 0"));
  // A backend without a section (sim) has no key of that name.
  EXPECT_THAT(device_error_of("devices:\n  arm: {sim: {}}\n"),
              HasSubstr("devices.arm.sim: unknown key 'sim'"));
  EXPECT_THAT(device_error_of("devices:\n  arm: {backend: robot}\n"),
              HasSubstr("devices.arm.backend: 'robot' is not one of: sim, mock, mock_rt, ur, abb"));
  // Without a section the chosen backend's defaults apply.
  const Scenario m = parse_scenario("devices:\n  tool_force: {backend: mock}\n", "s.yaml").scenario;
  EXPECT_EQ(m.devices.tool_force.section<hal::mock::MockConfig>().force_N,
            (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_THROW(m.devices.tool_force.section<hal::ur::UrConfig>(), std::logic_error);
}

TEST(DevicesConfig, ChoosingABackendKeepsItsSectionOrStartsFromItsDefaults) {
  DeviceConfig d;
  EXPECT_EQ(d.backend, "sim");
  ASSERT_TRUE(d.choose("mock_rt"));
  std::get<hal::mock::MockRtConfig>(d.settings).drop_every_n = 8;
  ASSERT_TRUE(d.choose("mock_rt"));  // the same: kept
  EXPECT_EQ(d.section<hal::mock::MockRtConfig>().drop_every_n, 8);
  ASSERT_TRUE(d.choose("mock"));
  ASSERT_TRUE(d.choose("mock_rt"));  // another in between: the defaults again
  EXPECT_EQ(d.section<hal::mock::MockRtConfig>().drop_every_n, 0);
  EXPECT_FALSE(d.choose("robot"));
  EXPECT_EQ(d.backend, "mock_rt");
}

TEST(DevicesConfig, TheResolvedFileHoldsTheChosenSectionAloneAndReadsBack) {
  const Scenario s = parse_scenario(
                         "devices:\n  arm: {backend: ur, ur: {host: 10.0.0.1}}\n  plate: {backend: "
                         "mock, mock: {force_N: [0, 0, 2]}}\n",
                         "s.yaml")
                         .scenario;
  const std::string resolved = to_yaml(s.devices);
  EXPECT_THAT(resolved, HasSubstr("arm:\n  backend: \"ur\"\n  ur:\n    host: \"10.0.0.1\"\n"));
  EXPECT_THAT(resolved,
              HasSubstr("plate:\n  backend: \"mock\"\n  mock:\n    force_N: [0, 0, 2]\n"));
  // The simulated devices: no section at all.
  EXPECT_THAT(resolved, HasSubstr("tool_force:\n  backend: \"sim\"\nplate:"));
  EXPECT_THAT(resolved, Not(HasSubstr("mock_rt")));
  EXPECT_THAT(resolved, Not(HasSubstr("serial")));
  const Scenario again = parse_scenario(to_yaml(s), "resolved.yaml").scenario;
  EXPECT_EQ(to_yaml(again), to_yaml(s));
  EXPECT_EQ(again.devices.plate.section<hal::mock::MockConfig>().force_N[2], 2.0);
}

TEST(DevicesConfig, TheSchemaDescribesEveryBackendsSectionEachForItsBackendOnly) {
  const YAML::Node schema = YAML::Load(scenario_json_schema());
  const YAML::Node arm = schema["properties"]["devices"]["properties"]["arm"];
  EXPECT_EQ(arm["properties"]["backend"]["default"].as<std::string>(), "sim");
  EXPECT_EQ(arm["properties"]["backend"]["enum"].size(), 8u);
  for (const char* backend : {"mock", "mock_rt", "ur", "abb", "command", "serial", "replay"}) {
    SCOPED_TRACE(backend);
    EXPECT_EQ(arm["properties"][backend]["type"].as<std::string>(), "object");
    EXPECT_EQ(arm["dependentSchemas"][backend]["properties"]["backend"]["const"].as<std::string>(),
              backend);
    EXPECT_EQ(arm["dependentSchemas"][backend]["required"][0].as<std::string>(), "backend");
  }
  EXPECT_EQ(arm["properties"]["ur"]["properties"]["rtde_port"]["default"].as<int>(), 30004);
  EXPECT_FALSE(arm["properties"]["sim"].IsDefined());
}

}  // namespace
}  // namespace testbed::scenario
