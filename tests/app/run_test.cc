// The demo end to end in sim: it draws a 50 mm square (measured from ink.csv), writes every
// output, and does so deterministically; a safety stop and Ctrl-C keep the log.
#include <gtest/gtest.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <thread>

#include "tests/app/run_helpers.h"

extern char** environ;

namespace testbed::app_test {
namespace {

namespace fs = std::filesystem;

TEST(EndToEnd, DemoDrawsTheSquareAndWritesEveryOutput) {
  const auto dir = out_dir("demo");
  const RunResult r =
      run_testbed("run " + scenario("demo.yaml") + " --no-render --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f :
       {"scenario.resolved.yaml", "log.csv", "ink.csv", "metrics.json", "paper.png"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const auto m = read_json(dir / "metrics.json");
  EXPECT_EQ(m["outcome"]["status"], "completed");
  // One stroke: the pen stays on the paper all the way round (no chatter, no skips).
  EXPECT_EQ(m["ink"]["strokes"], 1);
  EXPECT_NEAR(m["square"]["side_x_mm"].get<double>(), 50.0, 0.5);
  EXPECT_NEAR(m["square"]["side_y_mm"].get<double>(), 50.0, 0.5);
  EXPECT_NEAR(m["square"]["perimeter_mm"].get<double>(), 200.0, 1.0);
  // The ink lies on the paper's top surface (2 mm above the base) within 0.1 mm.
  EXPECT_NEAR(m["ink"]["z_mean_base_mm"].get<double>(), 2.0, 0.1);
  // Pressing 2 mm into a 500 N/m, 1 N preloaded, 15 g pen: 2.15 N (less the paper's sink).
  EXPECT_NEAR(m["ink"]["force_mean_N"].get<double>(), 2.15, 0.1);
  EXPECT_LT(m["tracking"]["draw_tip_error_rms_mm"].get<double>(), 0.3);

  const std::string ink = read_file(dir / "ink.csv");
  EXPECT_EQ(ink.substr(0, ink.find('\n')), "stroke,t,x,y,z,force");
  const std::string log = read_file(dir / "log.csv");
  const std::string header = log.substr(0, log.find('\n'));
  for (const char* column :
       {"t_s", "q_shoulder_pan_joint_rad", "qd_cmd_wrist_3_joint_rad_s", "tool0_x_m",
        "tool0_rz_rad", "tip_z_m", "tip_ref_x_m", "tool_force_N"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  const std::string resolved = read_file(dir / "scenario.resolved.yaml");
  EXPECT_NE(resolved.find("png_fps: 5"), std::string::npos);  // defaults are written too
}

TEST(EndToEnd, SameScenarioAndSeedGiveTheSameLogsBitForBit) {
  const auto a = out_dir("det_a"), b = out_dir("det_b");
  ASSERT_EQ(
      run_testbed("run " + scenario("demo.yaml") + " --no-render --seed 3 --out " + a.string())
          .exit_code,
      0);
  ASSERT_EQ(
      run_testbed("run " + scenario("demo.yaml") + " --no-render --seed 3 --out " + b.string())
          .exit_code,
      0);
  EXPECT_EQ(read_file(a / "log.csv"), read_file(b / "log.csv"));
  EXPECT_EQ(read_file(a / "ink.csv"), read_file(b / "ink.csv"));
  EXPECT_GT(read_file(a / "log.csv").size(), 100000u);
}

TEST(EndToEnd, SafetyStopExitsWith3AndKeepsTheLog) {
  const auto dir = out_dir("safety");
  // The pen presses with ~2.1 N while drawing: a 1.5 N limit must stop the run.
  const RunResult r =
      run_testbed("run " + scenario("demo.yaml") +
                  " --no-render --set safety.max_tool_force_N=1.5 --out " + dir.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("safety stop (tool_force)"), std::string::npos) << r.output;
  const auto m = read_json(dir / "metrics.json");
  EXPECT_EQ(m["outcome"]["status"], "safety_stop");
  EXPECT_EQ(m["outcome"]["safety_check"], "tool_force");
  const double t_stop = m["outcome"]["t_end_s"].get<double>();
  EXPECT_GT(t_stop, 1.0);
  // The log runs up to the stop.
  const std::string log = read_file(dir / "log.csv");
  const std::string last = log.substr(log.rfind('\n', log.size() - 2) + 1);
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), t_stop, 0.02);
  EXPECT_TRUE(fs::exists(dir / "ink.csv"));
}

TEST(EndToEnd, CtrlCStopsTheRunWithItsLogOnDisk) {
  const auto dir = out_dir("sigint");
  const auto file = write_scenario("sigint",
                                   "name: long_hold\ntask: {type: hold, hold_s: 3000}\n"
                                   "duration_s: 4000\n");
  const std::string cmd = std::string(TESTBED_BINARY) + " run " + file.string() +
                          " --no-render --out " + dir.string() + " > /dev/null 2>&1 & echo $!";
  FILE* p = popen(cmd.c_str(), "r");
  int pid = 0;
  ASSERT_EQ(fscanf(p, "%d", &pid), 1);
  pclose(p);
  for (int i = 0; i < 100 && !fs::exists(dir / "log.csv"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(kill(pid, SIGINT), 0);
  for (int i = 0; i < 100 && !fs::exists(dir / "metrics.json"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_TRUE(fs::exists(dir / "metrics.json"));
  const auto m = read_json(dir / "metrics.json");
  EXPECT_EQ(m["outcome"]["status"], "interrupted");
  const long cycles = m["run"]["cycles"].get<long>();
  EXPECT_GT(cycles, 10);
  const std::string log = read_file(dir / "log.csv");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), cycles + 1);  // every cycle flushed
}

// SIGHUP: the terminal closed, or the console that started the run died (its parent-death
// signal). Nobody reads the run's output any more: it stops as for Ctrl-C and prints to
// /dev/null. Before, SIGHUP ended it at once; and an orphan stopped by SIGTERM died of SIGPIPE
// at its next line (the stall note below), its metrics.json left "running".
TEST(EndToEnd, AHangUpStopsTheRunSafelyThoughNobodyReadsItsOutput) {
  const auto dir = out_dir("sighup");
  const auto file = write_scenario(
      "sighup",
      "name: hangup_hold\ncell: ur5_draw\nduration_s: 60\ntask: {type: hold, hold_s: 40}\n"
      "devices:\n  arm: {backend: mock_rt, mock_rt: {delay_every_n: 3, delay_s: 0.04}}\n"
      "  tool_force: {backend: mock, mock: {force_N: [0, 0, 1.5]}}\n");
  int output[2];
  ASSERT_EQ(pipe(output), 0);
  std::vector<std::string> args = {TESTBED_BINARY, "run",   file.string(),
                                   "--no-render",  "--out", dir.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, output[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, output[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, output[0]);
  pid_t pid = -1;
  ASSERT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  close(output[1]);
  for (int i = 0; i < 200 && !fs::exists(dir / "log.csv"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // stalls seen: a note to print
  close(output[0]);                                             // the reader is gone
  ASSERT_EQ(kill(pid, SIGHUP), 0);
  int status = 0;
  for (int i = 0; i < 400 && waitpid(pid, &status, WNOHANG) != pid; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal "
                                 << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const auto m = read_json(dir / "metrics.json");
  EXPECT_EQ(m["outcome"]["status"], "interrupted");
  EXPECT_GT(m["run"]["stalled_cycles"].get<long>(), 0);
}

}  // namespace
}  // namespace testbed::app_test
