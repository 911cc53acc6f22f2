// The `ur` backend end to end: `testbed run` with devices.arm.backend: ur against `testbed
// virtual ur` on loopback (both as child processes, as a user runs them). The lines are measured
// from the ink the virtual controller's physics made (its ink.csv), and compared with the same
// scenario on backend: sim; every injected fault ends in exit 4 with both logs on disk.
#include <gtest/gtest.h>

#include <cmath>

#include "hal/ur/rtde_client.h"
#include "net/tcp.h"
#include "scenario/loader.h"
#include "tasks/line_metrics.h"
#include "tests/app/run_helpers.h"
#include "tests/app/virtual_ur_process.h"
#include "tool/ink_recorder.h"

namespace testbed::app_test {
namespace {

namespace fs = std::filesystem;

// Loops that tolerate a shared 2-core CI machine: the timing is a benchmark figure, not a test.
// Under the sanitizers both processes run several times slower: wider still.
#ifdef TESTBED_SANITIZED
const std::string kTolerantTiming =
    " --set control.watchdog_periods=250 --set devices.arm.ur.robot_watchdog_s=2.0";
#else
const std::string kTolerantTiming =
    " --set control.watchdog_periods=40 --set devices.arm.ur.robot_watchdog_s=0.5";
#endif

// The two lines from an ink.csv (stroke,t,x,y,z,force), replayed through the ink recorder.
tasks::TwoLinesMetrics lines_from_ink(const fs::path& ink_csv, const Eigen::Vector2d& start,
                                      const Eigen::Vector2d& end) {
  const scenario::LoadedScenario loaded = scenario::load_scenario(scenario("ur5_lines_ik.yaml"));
  tool::InkRecorder ink(loaded.scenario.paper, fs::path());
  std::istringstream in(read_file(ink_csv));
  std::string line;
  std::getline(in, line);
  int previous_stroke = -1;
  while (std::getline(in, line)) {
    double v[6];
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4],
                    &v[5]) != 6) {
      continue;
    }
    const int stroke = static_cast<int>(v[0]);
    if (previous_stroke >= 0 && stroke != previous_stroke) {
      // The recorder splits strokes on lifts; replay one with two samples off the paper.
      ink.add(v[1], Eigen::Vector3d(v[2], v[3], v[4] + 0.01), 0.0);
      ink.add(v[1], Eigen::Vector3d(v[2], v[3], v[4] + 0.01), 0.0);
    }
    previous_stroke = stroke;
    ink.add(v[1], Eigen::Vector3d(v[2], v[3], v[4]), v[5]);
  }
  return tasks::measure_two_lines(ink.strokes_on_paper(), start, end);
}

struct Case {
  const char* name;
  const char* version;  // virtual controller --version
  int rate_hz;          // control.rate_hz of the client loop
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class UrLines : public ::testing::TestWithParam<Case> {};

TEST_P(UrLines, DrawsTheLinesOfTheSimWithinHalfAMillimetre) {
  const Case c = GetParam();
  const std::string rate = " --set control.rate_hz=" + std::to_string(c.rate_hz);
  const fs::path sim_out = out_dir(std::string("ur_lines_sim_") + c.name);
  const RunResult sim = run_testbed("run " + scenario("ur5_lines_ik.yaml") + " --no-render" + rate +
                                    " --out " + sim_out.string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;

  const fs::path out = out_dir(std::string("ur_lines_") + c.name);
  VirtualUrProcess robot(out, {"--version", c.version});
  ASSERT_TRUE(robot.ready()) << robot.output();
  const RunResult real =
      run_testbed("run " + scenario("ur5_lines_ik.yaml") + " --no-render " + robot.backend_sets() +
                  rate + kTolerantTiming + " --out " + (out / "run").string());
  const std::string robot_output = robot.stop();
  ASSERT_EQ(real.exit_code, 0) << real.output << "\n" << robot_output;
  EXPECT_NE(robot_output.find("scripts run 1"), std::string::npos) << robot_output;

  const nlohmann::json m = read_json(sim_out / "metrics.json");
  const Eigen::Vector2d start(m["lines"]["taught_start_on_paper_mm"][0].get<double>() / 1e3,
                              m["lines"]["taught_start_on_paper_mm"][1].get<double>() / 1e3);
  const Eigen::Vector2d end(m["lines"]["taught_end_on_paper_mm"][0].get<double>() / 1e3,
                            m["lines"]["taught_end_on_paper_mm"][1].get<double>() / 1e3);
  const tasks::TwoLinesMetrics in_sim = lines_from_ink(sim_out / "ink.csv", start, end);
  const tasks::TwoLinesMetrics on_robot = lines_from_ink(out / "virtual" / "ink.csv", start, end);
  std::printf(
      "%s: lengths %.4f %.4f mm (sim %.4f %.4f), spacing %.4f (sim %.4f), angle %.4f deg (sim "
      "%.4f), straightness %.4f %.4f mm (sim %.4f %.4f)\n",
      c.name, on_robot.line1.length_m * 1e3, on_robot.line2.length_m * 1e3,
      in_sim.line1.length_m * 1e3, in_sim.line2.length_m * 1e3, on_robot.spacing_m * 1e3,
      in_sim.spacing_m * 1e3, on_robot.angle_deg, in_sim.angle_deg,
      on_robot.line1.straightness_m * 1e3, on_robot.line2.straightness_m * 1e3,
      in_sim.line1.straightness_m * 1e3, in_sim.line2.straightness_m * 1e3);
  const double tol_m = 0.0005;
  EXPECT_EQ(on_robot.strokes, 2);
  EXPECT_NEAR(on_robot.line1.length_m, in_sim.line1.length_m, tol_m);
  EXPECT_NEAR(on_robot.line2.length_m, in_sim.line2.length_m, tol_m);
  EXPECT_NEAR(on_robot.spacing_m, in_sim.spacing_m, tol_m);
  EXPECT_NEAR(on_robot.line1.straightness_m, in_sim.line1.straightness_m, tol_m);
  EXPECT_NEAR(on_robot.line2.straightness_m, in_sim.line2.straightness_m, tol_m);
  // 0.5 mm across a 50 mm line.
  EXPECT_NEAR(on_robot.angle_deg, in_sim.angle_deg, std::atan(0.5 / 50.0) * 180.0 / M_PI);
  EXPECT_NEAR(on_robot.start_error_m, in_sim.start_error_m, tol_m);

  // The client side measured its loop on the robot's packets.
  const nlohmann::json real_m = read_json(out / "run" / "metrics.json");
  EXPECT_EQ(real_m["outcome"]["status"], "completed");
  EXPECT_TRUE(real_m["run"]["real_time"].get<bool>()) << real_m["run"].dump();
}

INSTANTIATE_TEST_SUITE_P(Versions, UrLines,
                         ::testing::Values(Case{"e_series_500hz", "e-series", 500},
                                           Case{"cb3_125hz", "cb3", 125}),
                         [](const auto& info) { return std::string(info.param.name); });

struct Fault {
  const char* name;
  const char* spec;   // --fault
  const char* cause;  // in the client's message
};

void PrintTo(const Fault& f, std::ostream* os) { *os << f.spec; }

class UrFaults : public ::testing::TestWithParam<Fault> {};

TEST_P(UrFaults, EndInASafeStopWithExit4AndBothLogs) {
  const Fault f = GetParam();
  const fs::path out = out_dir(std::string("ur_fault_") + f.name);
  VirtualUrProcess robot(out, {"--fault", f.spec});
  ASSERT_TRUE(robot.ready()) << robot.output();
  const RunResult r =
      run_testbed("run " + scenario("ur5_lines_ik.yaml") + " --no-render " + robot.backend_sets() +
                  kTolerantTiming + " --out " + (out / "run").string());
  robot.stop();
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find(f.cause), std::string::npos) << r.output;
  // Both logs hold the run up to the fault (about 1.5 s at 125 Hz and 500 Hz).
  const auto rows = [](const fs::path& csv) {
    std::istringstream in(read_file(csv));
    long n = 0;
    for (std::string line; std::getline(in, line);) ++n;
    return n - 1;
  };
  EXPECT_GT(rows(out / "run" / "log.csv"), 100) << r.output;
  EXPECT_GT(rows(out / "virtual" / "log.csv"), 500);
  const nlohmann::json m = read_json(out / "run" / "metrics.json");
  EXPECT_EQ(m["outcome"]["status"], "hardware_fault");
}

INSTANTIATE_TEST_SUITE_P(Injected, UrFaults,
                         ::testing::Values(Fault{"dropped_packets", "drop@1.5:1000", "went quiet"},
                                           Fault{"protective_stop", "protective_stop@1.5",
                                                 "protective stop"},
                                           Fault{"emergency_stop", "estop@1.5", "emergency stop"},
                                           Fault{"power_off", "power_off@1.5", "left RUNNING"},
                                           Fault{"disconnect", "disconnect@1.5", "arm (ur"}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(UrBadInput, RefusedPortNamesTheDeviceAndNothingMoves) {
  std::uint16_t port;
  {
    auto l = net::TcpListener::bind("127.0.0.1", 0);
    port = l.port();
  }  // closed: nothing listens there now
  const RunResult r = run_testbed(
      "run " + scenario("ur5_lines_ik.yaml") + " --no-render --set devices.arm.backend=ur --set " +
      "devices.arm.ur.host=127.0.0.1 --set devices.arm.ur.rtde_port=" + std::to_string(port) +
      " --out " + out_dir("ur_refused").string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("arm (ur)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("connection refused"), std::string::npos) << r.output;
}

TEST(UrBadInput, MissingHostAndTheIrb120CellAreScenarioErrors) {
  RunResult r =
      run_testbed("validate " + scenario("ur5_lines_ik.yaml") + " --set devices.arm.backend=ur");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("devices.arm.ur.host"), std::string::npos) << r.output;
  r = run_testbed("validate " + scenario("irb120_force_step.yaml") +
                  " --set devices.arm.backend=ur --set devices.arm.ur.host=127.0.0.1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not one"), std::string::npos) << r.output;
}

TEST(UrBadInput, ARateAboveTheControllersMaximumIsRefusedBeforeMotion) {
  const fs::path out = out_dir("ur_rate_cb3");
  VirtualUrProcess robot(out, {"--version", "cb3"});
  ASSERT_TRUE(robot.ready()) << robot.output();
  const RunResult r =
      run_testbed("run " + scenario("ur5_lines_ik.yaml") + " --no-render " + robot.backend_sets() +
                  " --set control.rate_hz=500 --out " + (out / "run").string());
  const std::string robot_output = robot.stop();
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("above this controller's maximum RTDE rate 125 Hz"), std::string::npos)
      << r.output;
  EXPECT_NE(robot_output.find("scripts run 0"), std::string::npos) << robot_output;
}

TEST(UrBadInput, AnotherClientHoldingTheRegistersIsNamed) {
  const fs::path out = out_dir("ur_in_use");
  VirtualUrProcess robot(out, {});
  ASSERT_TRUE(robot.ready()) << robot.output();
  hal::ur::RtdeClient other;
  other.connect("127.0.0.1", static_cast<std::uint16_t>(robot.rtde),
                std::chrono::milliseconds(2000));
  other.setup_inputs({"input_int_register_24"});
  const RunResult r = run_testbed("run " + scenario("ur5_lines_ik.yaml") + " --no-render " +
                                  robot.backend_sets() + " --out " + (out / "run").string());
  const std::string robot_output = robot.stop();
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("input_int_register_24 (in use by another RTDE client)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(robot_output.find("scripts run 0"), std::string::npos) << robot_output;
}

TEST(UrBadInput, APoweredOffRobotIsNamedUnlessPowerOnIsAllowed) {
  const fs::path out = out_dir("ur_powered_off");
  VirtualUrProcess robot(out, {"--powered-off"});
  ASSERT_TRUE(robot.ready()) << robot.output();
  const std::string hold = " --set task.type=hold --set task.hold_s=1 --set duration_s=5";
  RunResult r = run_testbed("run " + scenario("ur5_lines_ik.yaml") + " --no-render " +
                            robot.backend_sets() + hold + " --out " + (out / "run").string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("robot mode POWER_OFF"), std::string::npos) << r.output;
  // Allowed to: power on, brake release through the robot modes, then the run.
  r = run_testbed("run " + scenario("ur5_lines_ik.yaml") + " --no-render " + robot.backend_sets() +
                  hold + kTolerantTiming + " --set devices.arm.ur.power_on=true --out " +
                  (out / "run2").string());
  robot.stop();
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // Run time starts at the first state, after connecting and powering on.
  EXPECT_LT(read_json(out / "run2" / "metrics.json")["outcome"]["t_end_s"].get<double>(), 1.5);
}

// Issue 27: the controller serves one run after another (the first run's RTDE session is
// reaped when it hangs up, and its registers go to the next run).
TEST(UrRuns, RunAfterRunAgainstOneController) {
  const fs::path out = out_dir("ur_run_after_run");
  VirtualUrProcess robot(out, {});
  ASSERT_TRUE(robot.ready()) << robot.output();
  const std::string hold = " --set task.type=hold --set task.hold_s=0.5 --set duration_s=5";
  for (int i = 0; i < 3; ++i) {
    const RunResult r = run_testbed("run " + scenario("ur5_lines_ik.yaml") + " --no-render " +
                                    robot.backend_sets() + hold + kTolerantTiming + " --out " +
                                    (out / ("run" + std::to_string(i))).string());
    ASSERT_EQ(r.exit_code, 0) << "run " << i << ":\n" << r.output;
  }
  const std::string robot_output = robot.stop();
  EXPECT_NE(robot_output.find("scripts run 3"), std::string::npos) << robot_output;
}

}  // namespace
}  // namespace testbed::app_test
