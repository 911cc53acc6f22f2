// The backend registry: one row per section type; the rows' own checks (the UR and ABB arms'
// cells and hosts, EGM's period, sensors that are the arm's controller's) name the key at fault;
// the follower rule; and the rig built by looping over the rows, each device from its section.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hal/abb/egm_sample_period.h"
#include "hal/backends/backend_registry.h"
#include "kinematics/robots.h"

namespace testbed::hal::backends {
namespace {

using Names = scenario::Choices<DeviceSettings>;

CellContext ur5_cell() {
  const auto r = kinematics::ur5_spec();
  CellContext c;
  c.cell = "ur5_draw";
  c.arm_info = {r.joint_names, r.q_min_rad, r.q_max_rad, r.max_joint_speed_rad_s};
  c.q_initial_rad = Eigen::VectorXd::Zero(6);
  c.force_sensors = {"tool_force"};
  return c;
}

CellContext irb120_cell() {
  CellContext c = ur5_cell();
  c.cell = "irb120_fingerprint";
  c.force_sensors = {"tool_force", "plate", "wrist"};
  return c;
}

// The key a check names, or "" when it passes.
std::string failing_key(const scenario::DevicesConfig& d, const CellContext& cell) {
  try {
    check_devices(d, cell);
  } catch (const BackendConfigError& e) {
    return e.key();
  }
  return "";
}

TEST(BackendRegistry, EverySectionTypeHasItsRowInOrder) {
  const std::vector<std::string> names = Names::names();
  ASSERT_EQ(registry().size(), names.size());
  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(registry()[i].name, names[i]);
  // Served devices follow from the factories a row has.
  EXPECT_TRUE(find_backend("sim")->provides_fingerprint());
  EXPECT_FALSE(find_backend("serial")->provides_arm());
  EXPECT_TRUE(find_backend("serial")->provides_force_sensors());
  EXPECT_FALSE(find_backend("command")->provides_force_sensors());
  EXPECT_EQ(find_backend("sim")->section_yaml(), "");
  EXPECT_EQ(find_backend("mock")->section_yaml(), "force_N: [0, 0, 0]\n");
}

TEST(BackendRegistry, TheUrAndAbbArmsAreCheckedByTheirRows) {
  scenario::DevicesConfig d;
  d.arm.choose("ur");
  EXPECT_EQ(failing_key(d, ur5_cell()), "devices.arm.ur.host");
  std::get<ur::UrConfig>(d.arm.settings).host = "127.0.0.1";
  EXPECT_EQ(failing_key(d, ur5_cell()), "devices.tool_force.backend");  // a sim sensor
  resolve_followers(d, ur5_cell());
  EXPECT_EQ(d.tool_force.backend, "ur");  // the controller's TCP force
  EXPECT_EQ(failing_key(d, ur5_cell()), "");
  EXPECT_EQ(failing_key(d, irb120_cell()), "devices.arm.backend");  // not a UR cell

  scenario::DevicesConfig a;
  a.arm.choose("abb");
  std::get<abb::AbbConfig>(a.arm.settings).host = "127.0.0.1";
  for (const char* device : {"tool_force", "wrist"}) {
    (std::string(device) == "wrist" ? a.wrist : a.tool_force).choose("abb");
  }
  a.plate.choose("mock");
  resolve_followers(a, irb120_cell());  // no follower rule for abb: unchanged
  EXPECT_EQ(a.tool_force.backend, "abb");
  CellContext cell = irb120_cell();
  for (const auto& [period_s, ok] :
       {std::pair{0.004, true}, std::pair{0.008, true}, std::pair{0.012, true},
        std::pair{0.005, false}, std::pair{0.002, false}}) {
    cell.control_period_s = period_s;
    EXPECT_EQ(failing_key(a, cell), ok ? "" : "control.rate_hz") << period_s;
    EXPECT_EQ(abb::egm_sample_ms(period_s).has_value(), ok) << period_s;
  }
  EXPECT_EQ(abb::egm_sample_ms(0.012).value_or(0), 12);
  cell.control_period_s = 0.004;
  a.plate.choose("abb");
  EXPECT_EQ(failing_key(a, cell), "devices.plate.backend");  // an IRC5 has no plate sensor
}

TEST(BackendRegistry, ASensorOfTheArmsControllerNeedsThatArm) {
  scenario::DevicesConfig d;
  d.arm.choose("mock");
  d.tool_force.choose("ur");
  EXPECT_EQ(failing_key(d, ur5_cell()), "devices.tool_force.backend");
  d.tool_force.choose("command");  // serves no force sensor
  EXPECT_EQ(failing_key(d, ur5_cell()), "devices.tool_force.backend");
  d.tool_force.choose("serial");
  EXPECT_EQ(failing_key(d, ur5_cell()), "devices.tool_force.serial.port");
  d.tool_force.choose("mock");
  EXPECT_EQ(failing_key(d, ur5_cell()), "");
  d.plate.choose("mock");  // the UR5 cell has no plate
  EXPECT_EQ(failing_key(d, ur5_cell()), "devices.plate.backend");
}

TEST(BackendRegistry, TheRigIsBuiltFromEachDevicesSection) {
  scenario::DevicesConfig d;
  d.arm.choose("mock");
  d.tool_force.choose("mock");
  d.plate.choose("mock");
  d.wrist.choose("mock_rt");
  std::get<mock::MockConfig>(d.plate.settings).force_N = {0.0, 0.0, 2.5};
  std::get<mock::MockRtConfig>(d.wrist.settings).force_N = {0.5, 0.0, -1.0};
  CellContext cell = irb120_cell();
  ASSERT_EQ(failing_key(d, cell), "");
  AssembledRig built = assemble_rig(d, cell);
  ASSERT_TRUE(built.rig);
  EXPECT_FALSE(built.sim);
  EXPECT_DOUBLE_EQ(built.rig->clock().period_s(), cell.control_period_s);
  ASSERT_TRUE(built.rig->has_tool_force());
  ForceSensor* plate = built.rig->force_sensor("plate");
  ForceSensor* wrist = built.rig->force_sensor("wrist");
  ASSERT_TRUE(plate && wrist);
  EXPECT_EQ(built.rig->describe(*wrist), "wrist (mock_rt)");
  EXPECT_EQ(plate->info().frame, "plate");
  EXPECT_EQ(wrist->info().axes, 3);
  ASSERT_TRUE(built.rig->start());
  ForceReading r;
  ASSERT_TRUE(plate->read(r));
  EXPECT_DOUBLE_EQ(r.force_N.z(), 2.5);
  built.rig->stop();
}

// Off the simulation only a capture tool serves fingerprint sensors, whichever arm: the hint
// says so for an arm with sensor hints of its own (abb) and one without (mock).
TEST(BackendRegistry, ASimFingerprintWithoutTheSimArmIsToldOfTheCaptureTool) {
  CellContext cell = irb120_cell();
  cell.fingerprint_sensor_ids = {"jig"};
  for (const char* arm : {"mock", "abb"}) {
    SCOPED_TRACE(arm);
    scenario::DevicesConfig d;
    d.arm.choose(arm);
    if (std::string(arm) == "abb") std::get<abb::AbbConfig>(d.arm.settings).host = "127.0.0.1";
    for (scenario::DeviceConfig* s : {&d.tool_force, &d.plate, &d.wrist}) s->choose("mock");
    try {
      check_devices(d, cell);
      ADD_FAILURE() << "a sim fingerprint passed with the arm on " << arm;
    } catch (const BackendConfigError& e) {
      EXPECT_EQ(e.key(), "devices.fingerprint.backend");
      EXPECT_THAT(e.what(), ::testing::EndsWith("(command: the vendor's capture tool)"));
    }
  }
}

}  // namespace
}  // namespace testbed::hal::backends
