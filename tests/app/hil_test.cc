// The HAL made for hardware, end to end through the testbed binary: backends by name and mixed
// rigs, the watchdog on a streaming backend, the drawing's contact check, and the split between
// the simulated world (world:) and what the robot side is told (tool:).
#include <gtest/gtest.h>

#include "tests/app/run_helpers.h"

namespace testbed::app_test {
namespace {

namespace fs = std::filesystem;

// Column `name` of a CSV file, every row.
std::vector<double> csv_column(const fs::path& file, const std::string& name) {
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);
  std::istringstream header(line);
  int index = -1;
  std::string cell;
  for (int i = 0; std::getline(header, cell, ','); ++i) {
    if (cell == name) index = i;
  }
  std::vector<double> values;
  if (index < 0) return values;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (int i = 0; std::getline(row, cell, ','); ++i) {
      if (i == index) values.push_back(std::stod(cell));
    }
  }
  return values;
}

// `testbed run <scenario> --no-render <sets> --out <fresh folder named test>`.
RunResult run(const std::string& scenario_file, const std::string& sets, const std::string& test) {
  return run_testbed("run " + scenario(scenario_file) + " --no-render " + sets + " --out " +
                     out_dir(test).string());
}

fs::path dir_of(const std::string& test) {
  return fs::temp_directory_path() / ("testbed_app_test_" + test);
}

bool says(const RunResult& r, const std::string& text) {
  return r.output.find(text) != std::string::npos;
}

TEST(Backends, ListsEveryBackendWithItsKeys) {
  const RunResult r = run_testbed("backends");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* want : {"\nsim\n", "\nmock\n", "\nmock_rt\n", "devices.<device>.mock_rt:",
                           "silent_after_s: 0", "drop_every_n: 0", "force_N: [0, 0, 0]"}) {
    EXPECT_TRUE(says(r, want)) << want << "\n" << r.output;
  }
}

// Hardware in the loop's shape: the sim arm closing the loop on its wrist sensor, with the plate
// load cell served by another backend.
TEST(MixedRig, SimArmWithAPlateFromAnotherBackend) {
  const RunResult r = run("irb120_force_step.yaml",
                          "--set task.force.sensor=wrist --set devices.plate.backend=mock"
                          " --set devices.plate.mock.force_N=[0,0,1.5]",
                          "mixed_rig");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path dir = dir_of("mixed_rig");
  const auto plate = csv_column(dir / "log.csv", "plate_force_N");
  ASSERT_GT(plate.size(), 300u);
  for (double f : plate) ASSERT_EQ(f, 1.5);  // the mock plate, every cycle
  const auto truth = csv_column(dir / "log.csv", "plate_force_true_N");
  EXPECT_GT(*std::max_element(truth.begin(), truth.end()), 4.0);  // the sim plate is pressed
  const auto m = read_json(dir / "metrics.json");
  EXPECT_EQ(m["backends"]["arm"], "sim");
  EXPECT_EQ(m["backends"]["plate"], "mock");
  EXPECT_NEAR(m["force_control"]["step"]["steady_state_error_N"].get<double>(), 0.0, 0.2);
}

TEST(MixedRig, ASimulatedSensorNeedsTheSimulatedArm) {
  const RunResult r = run("demo.yaml", "--set devices.arm.backend=mock", "sim_sensor_mock_arm");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(says(r,
                   "devices.tool_force.backend: a simulated tool_force needs the simulated "
                   "arm (devices.arm.backend is 'mock')"))
      << r.output;
  EXPECT_FALSE(fs::exists(dir_of("sim_sensor_mock_arm")));
}

TEST(MixedRig, ASimOnlyKeyWithoutTheSimIsAnError) {
  const RunResult r = run("demo.yaml",
                          "--set devices.arm.backend=mock --set devices.tool_force.backend=mock"
                          " --set world.tool.stiffness_N_m=800",
                          "sim_only_key");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(says(r, "world.tool.stiffness_N_m: sim only")) << r.output;
}

// A streaming arm that goes quiet: exit 4 after the watchdog's limit, the cause named, the log
// kept up to the fault.
TEST(Watchdog, ASilentArmStopsTheRunWithExitCode4) {
  const RunResult r =
      run("demo.yaml",
          "--set task.type=hold --set task.hold_s=3 --set devices.arm.backend=mock_rt"
          " --set devices.tool_force.backend=mock"
          " --set devices.arm.mock_rt.silent_after_s=0.4"
          " --set control.watchdog_periods=10",
          "watchdog_arm");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_TRUE(says(r,
                   "watchdog: arm (mock_rt) went quiet: no state for 80.0 ms (10.0 control "
                   "periods of 8.0 ms)"))
      << r.output;
  const fs::path dir = dir_of("watchdog_arm");
  const auto t = csv_column(dir / "log.csv", "t_s");
  ASSERT_GE(t.size(), 25u);  // 0.4 s at 125 Hz is 50 cycles
  EXPECT_LE(t.back(), 1.0);  // ended at the silence, not after the 3 s hold
  const auto m = read_json(dir / "metrics.json");
  EXPECT_EQ(m["outcome"]["status"], "hardware_fault");
  EXPECT_EQ(m["run"]["real_time"], true);
}

// The default watchdog is a time an ordinary PC meets (100 ms): a 40 ms stall every 0.2 s,
// what this machine shows while compiling (docs/safety.md), is counted and reported, and the
// run goes on. The old default, three periods (24 ms at 125 Hz), stopped such runs (exit 4).
TEST(Watchdog, TheDefaultRidesOutTheStallsOfAnOrdinaryPcAndCountsThem) {
  const RunResult r =
      run("demo.yaml",
          "--set task.type=hold --set task.hold_s=1 --set devices.arm.backend=mock_rt"
          " --set devices.tool_force.backend=mock"
          " --set devices.arm.mock_rt.delay_every_n=25 --set devices.arm.mock_rt.delay_s=0.04",
          "watchdog_stalls");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_json(dir_of("watchdog_stalls") / "metrics.json");
  EXPECT_DOUBLE_EQ(m["run"]["watchdog_s"].get<double>(), 0.1);
  // About 1 s with a stall every 25 states: 4 or 5 of them, each a gap of ~5 periods.
  EXPECT_GE(m["run"]["stalled_cycles"].get<long>(), 3) << m["run"].dump();
  EXPECT_GE(m["run"]["cycle_period_s"]["max"].get<double>(), 0.035);
  EXPECT_TRUE(says(r, "control periods after the one before")) << r.output;
}

TEST(Watchdog, DroppedStatesAreCountedInMetrics) {
  const RunResult r =
      run("demo.yaml",
          "--set task.type=hold --set task.hold_s=1 --set devices.arm.backend=mock_rt"
          " --set devices.tool_force.backend=mock"
          " --set devices.arm.mock_rt.drop_every_n=8"
          " --set control.watchdog_periods=20",
          "watchdog_drops");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_json(dir_of("watchdog_drops") / "metrics.json");
  // About 1 s at 125 Hz with one state in eight lost: ~15 drops, each a two-period gap on the
  // wall clock. A state before a drop that comes a quarter period late (2 ms: a loaded CI
  // machine, or the sanitizers) closes that gap below the 1.75 periods the clock counts as a
  // miss, so the count is not held exactly here; it is where time is scripted or the packets
  // are sent by hand (ControlLoop.CountsExactlyTheGapsItsClockReports,
  // RealTimeClock.CountsAtLeastEveryGapAndEveryOvertakenPacket). Here: the drops reach the
  // metrics, and they are no more than the periods of the run.
  EXPECT_GE(m["run"]["missed_cycles"].get<long>(), 1) << m["run"].dump();
  EXPECT_LE(m["run"]["missed_cycles"].get<long>(), 125 + 25) << m["run"].dump();
  EXPECT_GE(m["run"]["cycle_period_s"]["max"].get<double>(), 0.014);
  EXPECT_EQ(m["run"]["log_queue"]["dropped_rows"].get<long>(), 0);
}

// The contact check. A tool 5 mm longer than the pen (within its travel, so it passes the
// geometry check): the pen never reaches the paper.
TEST(ContactCheck, APenThatNeverTouchesStopsTheRun) {
  const RunResult r = run("demo.yaml", "--set tool.tip_offset_m=[0,0,0.125]", "contact_never");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  for (const char* want :
       {"safety stop (contact)", "pen-down without contact", "the paper should be at z = 2.0 mm",
        "note: tool.tip_offset_m = [0, 0, 0.125] m"}) {
    EXPECT_TRUE(says(r, want)) << want << "\n" << r.output;
  }
  const auto m = read_json(dir_of("contact_never") / "metrics.json");
  EXPECT_EQ(m["outcome"]["safety_check"], "contact");
  EXPECT_EQ(m["tool_belief_vs_world"][0]["key"], "tool.tip_offset_m");
  EXPECT_EQ(m["ink"]["samples"], 0);
}

// A tool believed 5 mm shorter: the pen meets the paper 5 mm above where it should.
TEST(ContactCheck, ContactFarFromThePaperStopsTheRun) {
  const RunResult r = run("demo.yaml", "--set tool.tip_offset_m=[0,0,0.115]", "contact_high");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(says(r, "the pen touched at z = 7.0 mm")) << r.output;
  EXPECT_TRUE(says(r, "the paper should be at z = 2.0 mm (paper.center_m), tolerance 3.0 mm"))
      << r.output;
}

// 30 mm longer than the model's pen: more than its 6 mm travel, refused before anything moves.
TEST(ContactCheck, AToolFurtherThanItsTravelFromTheModelIsBadInput) {
  const RunResult r = run("demo.yaml", "--set tool.tip_offset_m=[0,0,0.15]", "contact_tool_015");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(says(r,
                   "tool.tip_offset_m: [0, 0, 0.15] m puts the tip 30.0 mm from the model's "
                   "tool tip ([0, 0, 0.12] m from tool0), more than the tool's travel (6.0 mm)"))
      << r.output;
  EXPECT_FALSE(fs::exists(dir_of("contact_tool_015")));
}

TEST(ContactCheck, APaperDeclared5mmTooHighIsBadInput) {
  const RunResult r = run("demo.yaml", "--set paper.center_m=[0.45,0,0.007]", "contact_paper");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(says(r, "paper.center_m: [0.4500, 0.0000, 0.0070] m is not where the model's paper"))
      << r.output;
}

// Drawing on a rig with no paper (mock arm and pen sensor) drew nothing: it never exits 0.
TEST(ContactCheck, ADrawingOnARigWithoutPaperNeverCompletes) {
  const RunResult r =
      run("demo.yaml", "--set devices.arm.backend=mock --set devices.tool_force.backend=mock",
          "contact_mock");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(says(r, "pen-down without contact")) << r.output;
}

TEST(ContactCheck, EveryPenDownOfTheShippedDrawingsIsChecked) {
  const RunResult r = run("ur5_lines_ik.yaml", "", "contact_lines");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_json(dir_of("contact_lines") / "metrics.json");
  EXPECT_EQ(m["tracking"]["pen_downs_checked"], 2);  // two lines, two pen-downs
  EXPECT_LT(m["tracking"]["contact_height_error_max_mm"].get<double>(), 0.5);
}

// A belief that differs from the world is allowed (robustness studies), and said.
TEST(Belief, AToolStiffnessUnlikeTheModelsIsReportedNotRefused) {
  const RunResult r = run("demo.yaml", "--set tool.spring_stiffness_N_m=800", "belief_k");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(says(r,
                   "note: tool.spring_stiffness_N_m = 800 N/m (what the robot side is told) "
                   "differs from the simulated tool's 500 N/m"))
      << r.output;
  const auto m = read_json(dir_of("belief_k") / "metrics.json");
  EXPECT_EQ(m["tool_belief_vs_world"][0]["world"], "500 N/m");
}

// The world's pen is what the physics uses: a stiffer sim pen presses harder at the same
// commanded compression (F = k q + preload, preload kept).
TEST(Belief, TheWorldsPenStiffnessChangesTheContactForce) {
  ASSERT_EQ(run("demo.yaml", "", "world_pen_500").exit_code, 0);
  const RunResult r = run("demo.yaml", "--set world.tool.stiffness_N_m=1000", "world_pen_1000");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto force = [](const std::string& test) {
    return read_json(dir_of(test) / "metrics.json")["force"]["tool_force_mean_drawing_N"]
        .get<double>();
  };
  const double f_soft = force("world_pen_500"), f_stiff = force("world_pen_1000");
  // 2 mm planned compression: 500 * 0.002 + 1 = 2 N against 1000 * 0.002 + 1 = 3 N (the servo
  // presses a little less than planned).
  EXPECT_NEAR(f_soft, 2.0, 0.3);
  EXPECT_NEAR(f_stiff - f_soft, 1.0, 0.3);
}

}  // namespace
}  // namespace testbed::app_test
