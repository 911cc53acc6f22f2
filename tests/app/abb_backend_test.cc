// The `abb` backend end to end: `testbed run` with devices.arm.backend: abb against `testbed
// virtual abb` on loopback (both child processes, as a user runs them). The force step closes
// its loop on the robot's measured force (EGM measuredForce: the virtual controller's simulated
// wrist sensor) and meets the step metrics of the same scenario on backend: sim within 10 %;
// every injected fault ends in exit 4 with both logs on disk; bad input is named before motion.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "tests/app/run_helpers.h"
#include "tests/app/virtual_abb_process.h"

namespace testbed::app_test {
namespace {

namespace fs = std::filesystem;

// Loops that tolerate a shared 2-core CI machine: the timing is a benchmark figure, not a test.
#ifdef TESTBED_SANITIZED
const std::string kTolerantTiming =
    " --set control.watchdog_periods=100 --set devices.arm.abb.egm_watchdog_s=2.0 --set "
    "devices.arm.abb.comm_timeout_s=3.0";
#else
const std::string kTolerantTiming =
    " --set control.watchdog_periods=25 --set devices.arm.abb.egm_watchdog_s=0.5 --set "
    "devices.arm.abb.comm_timeout_s=1.0";
#endif

// The force step closes on the robot's force sensor (the wrist) on both backends.
const std::string kWristLoop = " --set task.force.sensor=wrist";

// irb120_force_step.yaml without its world: section (what the simulated world is belongs to the
// virtual controller, which reads the original; with a real arm world: keys are an error).
fs::path force_step_without_world() {
  std::istringstream in(read_file(scenario("irb120_force_step.yaml")));
  std::string out, line;
  bool skipping = false;
  while (std::getline(in, line)) {
    const bool top_level = !line.empty() && line[0] != ' ' && line[0] != '#';
    if (top_level) skipping = line.rfind("world:", 0) == 0;
    if (!skipping) out += line + "\n";
  }
  return write_scenario("abb_force_step", out);
}

long rows(const fs::path& csv) {
  std::istringstream in(read_file(csv));
  long n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n - 1;
}

TEST(AbbForceStep, MeetsTheStepMetricsOfTheSimWithinTenPercent) {
  const fs::path sim_out = out_dir("abb_force_step_sim");
  const RunResult sim = run_testbed("run " + scenario("irb120_force_step.yaml") + " --no-render" +
                                    kWristLoop + " --out " + sim_out.string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;

  const fs::path out = out_dir("abb_force_step");
  VirtualAbbProcess robot(out, {"--scenario", scenario("irb120_force_step.yaml")});
  ASSERT_TRUE(robot.ready()) << robot.output();
  const RunResult real = run_testbed("run " + force_step_without_world().string() +
                                     " --no-render " + robot.backend_sets() + kWristLoop +
                                     kTolerantTiming + " --out " + (out / "run").string());
  const std::string robot_output = robot.stop();
  ASSERT_EQ(real.exit_code, 0) << real.output << "\n" << robot_output;

  const nlohmann::json s = read_json(sim_out / "metrics.json")["force_control"]["step_measured"];
  const nlohmann::json a =
      read_json(out / "run" / "metrics.json")["force_control"]["step_measured"];
  std::printf(
      "sim: rise %.4f s overshoot %.3f %% settling %.4f s; abb: rise %.4f s overshoot "
      "%.3f %% settling %.4f s\n",
      s["rise_time_10_90_s"].get<double>(), s["overshoot_percent"].get<double>(),
      s["settling_time_2_s"].get<double>(), a["rise_time_10_90_s"].get<double>(),
      a["overshoot_percent"].get<double>(), a["settling_time_2_s"].get<double>());
  for (const char* key : {"rise_time_10_90_s", "settling_time_2_s"}) {
    const double want = s[key].get<double>();
    EXPECT_NEAR(a[key].get<double>(), want, 0.10 * want) << key;
  }
  // Overshoot in percent of the step: 10 % of the sim's, or half a percentage point where the
  // sim's is near zero (one control period of difference moves it by about that).
  const double overshoot = s["overshoot_percent"].get<double>();
  EXPECT_NEAR(a["overshoot_percent"].get<double>(), overshoot, std::max(0.10 * overshoot, 0.5));

  // The loop ran on the robot's packets; the controller logged the plate's true force.
  const nlohmann::json m = read_json(out / "run" / "metrics.json");
  EXPECT_EQ(m["outcome"]["status"], "completed");
  EXPECT_TRUE(m["run"]["real_time"].get<bool>()) << m["run"].dump();
  EXPECT_GT(rows(out / "virtual" / "log.csv"), 1000);
  EXPECT_NE(read_file(out / "virtual" / "log.csv").find("plate_force_true_N"), std::string::npos);
  EXPECT_NE(robot_output.find("logins refused 0"), std::string::npos) << robot_output;
}

struct Fault {
  const char* name;
  const char* spec;   // --fault
  const char* cause;  // in the client's message
};

void PrintTo(const Fault& f, std::ostream* os) { *os << f.spec; }

class AbbFaults : public ::testing::TestWithParam<Fault> {};

TEST_P(AbbFaults, EndInASafeStopWithExit4AndBothLogs) {
  const Fault f = GetParam();
  const fs::path out = out_dir(std::string("abb_fault_") + f.name);
  VirtualAbbProcess robot(out, {"--fault", f.spec});
  ASSERT_TRUE(robot.ready()) << robot.output();
  const RunResult r = run_testbed("run " + force_step_without_world().string() + " --no-render " +
                                  robot.backend_sets() + kWristLoop + kTolerantTiming + " --out " +
                                  (out / "run").string());
  robot.stop();
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find(f.cause), std::string::npos) << r.output;
  // Both logs hold the run up to the fault (1.5 s: 75 rows at 50 Hz, 375 cycles of 4 ms).
  EXPECT_GT(rows(out / "run" / "log.csv"), 50) << r.output;
  EXPECT_GT(rows(out / "virtual" / "log.csv"), 300);
  EXPECT_TRUE(fs::exists(out / "virtual" / "controller_log.txt"));
  const nlohmann::json m = read_json(out / "run" / "metrics.json");
  EXPECT_EQ(m["outcome"]["status"], "hardware_fault");
}

INSTANTIATE_TEST_SUITE_P(Injected, AbbFaults,
                         ::testing::Values(Fault{"silence", "silence@1.5", "went quiet"},
                                           Fault{"motors_off", "motors_off@1.5", "motors went off"},
                                           Fault{"rapid_stop", "rapid_stop@1.5",
                                                 "RAPID program stopped"},
                                           Fault{"dropped", "drop@1.5:1000", "went quiet"}),
                         [](const auto& info) { return std::string(info.param.name); });

// One EgmRobot 100 ms late: it arrives after five newer ones and is dropped; the loop runs on.
TEST(AbbLatePacket, IsDroppedAndTheRunCompletes) {
  const fs::path out = out_dir("abb_late_packet");
  VirtualAbbProcess robot(out, {"--fault", "delay@1.5:0.1"});
  ASSERT_TRUE(robot.ready()) << robot.output();
  const RunResult r = run_testbed("run " + force_step_without_world().string() + " --no-render " +
                                  robot.backend_sets() + kWristLoop + kTolerantTiming + " --out " +
                                  (out / "run").string());
  robot.stop();
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // Exactly one: the virtual controller delays one EgmRobot (its seqno s) and keeps sending the
  // newer ones from the same thread in order, so s arrives after s + 1 (UDP on loopback keeps
  // a sender's order) and is the only datagram older than the newest. It would arrive in order
  // only if that thread sent nothing for the whole 100 ms (25 periods at 250 Hz).
  EXPECT_NE(r.output.find("1 out of order dropped"), std::string::npos) << r.output;
  // The gap it left (two periods between s - 1 and s + 1) is measured on the wall clock and
  // closes if s - 1 came 1 ms late, so it is not asserted here (the clock's accounting has
  // exact tests of its own: RealTimeClock.CountsAtLeastEveryGapAndEveryOvertakenPacket).
  EXPECT_EQ(read_json(out / "run" / "metrics.json")["outcome"]["status"], "completed");
}

TEST(AbbBadInput, TheUr5CellAndSimulatedSensorsAreScenarioErrors) {
  RunResult r = run_testbed("validate " + scenario("ur5_lines_ik.yaml") +
                            " --set devices.arm.backend=abb --set devices.arm.abb.host=127.0.0.1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("devices.arm.backend"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("abb backend drives an ABB IRB120"), std::string::npos) << r.output;
  r = run_testbed("validate " + force_step_without_world().string() +
                  " --set devices.arm.backend=abb");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("devices.arm.abb.host"), std::string::npos) << r.output;
  // The sensors left on the simulation: named, with what to give them instead.
  r = run_testbed("validate " + force_step_without_world().string() +
                  " --set devices.arm.backend=abb --set devices.arm.abb.host=127.0.0.1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("devices.tool_force.backend"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Force Control option"), std::string::npos) << r.output;
  // The world: section with a real arm.
  r = run_testbed("validate " + scenario("irb120_force_step.yaml") +
                  " --set devices.arm.backend=abb --set devices.arm.abb.host=127.0.0.1 --set "
                  "devices.tool_force.backend=abb --set devices.wrist.backend=abb --set "
                  "devices.plate.backend=mock");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("world."), std::string::npos) << r.output;
  // A loop rate EGM cannot run at.
  r = run_testbed("validate " + force_step_without_world().string() +
                  " --set devices.arm.backend=abb --set devices.arm.abb.host=127.0.0.1 --set "
                  "devices.tool_force.backend=abb --set devices.wrist.backend=abb --set "
                  "devices.plate.backend=mock --set control.rate_hz=100");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("control.rate_hz"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("multiple of 4 ms"), std::string::npos) << r.output;
}

TEST(AbbBadInput, RefusedCredentialsAreNamedAndNothingMoves) {
  const fs::path out = out_dir("abb_credentials");
  VirtualAbbProcess robot(out, {});
  ASSERT_TRUE(robot.ready()) << robot.output();
  const RunResult r = run_testbed(
      "run " + force_step_without_world().string() + " --no-render " + robot.backend_sets() +
      kWristLoop + " --set devices.arm.abb.password=wrong --out " + (out / "run").string());
  const std::string robot_output = robot.stop();
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("credentials"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'Default User'"), std::string::npos) << r.output;
  // The controller: motors still off, RAPID never started, no EGM; the refusal in its log.
  EXPECT_NE(robot_output.find("motors off RAPID stopped"), std::string::npos) << robot_output;
  EXPECT_NE(robot_output.find("EgmSensor received 0"), std::string::npos) << robot_output;
  // One refused login: a wrong password is not tried again.
  EXPECT_NE(robot_output.find("logins refused 1;"), std::string::npos) << robot_output;
  EXPECT_NE(read_file(out / "virtual" / "controller_log.txt").find("login refused"),
            std::string::npos);
}

TEST(AbbBadInput, AnEgmPeerSendingGarbageIsNamed) {
  const fs::path out = out_dir("abb_garbage");
  VirtualAbbProcess robot(out, {"--fault", "garbage@0"});
  ASSERT_TRUE(robot.ready()) << robot.output();
  const RunResult r =
      run_testbed("run " + force_step_without_world().string() + " --no-render " +
                  robot.backend_sets() + kWristLoop + " --out " + (out / "run").string());
  const std::string robot_output = robot.stop();
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("not EgmRobot messages"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("arm (abb)"), std::string::npos) << r.output;
  // Nothing moved: the backend never answered with a target.
  EXPECT_NE(robot_output.find("EgmSensor received 0"), std::string::npos) << robot_output;
}

TEST(AbbBadInput, NoControllerIsNamed) {
  std::uint16_t port, egm_port;
  {
    auto l = net::TcpListener::bind("127.0.0.1", 0);
    port = l.port();
    auto u = net::UdpSocket::bind("127.0.0.1", 0);
    egm_port = u.local_port();
  }  // closed: nothing listens there now
  const RunResult r = run_testbed(
      "run " + force_step_without_world().string() +
      " --no-render --set devices.arm.backend=abb --set devices.arm.abb.host=127.0.0.1 --set "
      "devices.arm.abb.rws_port=" +
      std::to_string(port) + " --set devices.arm.abb.egm_port=" + std::to_string(egm_port) +
      " --set devices.tool_force.backend=abb --set devices.wrist.backend=abb --set "
      "devices.plate.backend=mock --set devices.arm.abb.connect_timeout_s=1 --out " +
      out_dir("abb_refused").string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("arm (abb)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("RWS 127.0.0.1:" + std::to_string(port)), std::string::npos) << r.output;
}

}  // namespace
}  // namespace testbed::app_test
