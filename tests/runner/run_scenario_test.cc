// runner::run_scenario as a library call: what it returns is what it wrote, it prints nothing,
// and the caller's stop flag reaches the control loop.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include "runner/run_scenario.h"

namespace testbed::runner {
namespace {

namespace fs = std::filesystem;

std::string scenario(const std::string& name) {
  return std::string(TESTBED_SOURCE_DIR) + "/scenarios/" + name;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("testbed_runner_test_" + name);
  fs::remove_all(dir);
  return dir;
}

long csv_rows(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  long rows = -1;  // the header
  while (std::getline(in, line)) ++rows;
  return rows;
}

RunRequest hold(const fs::path& out) {
  RunRequest r;
  r.scenario_file = scenario("irb120_hold.yaml");
  r.out_dir = out.string();
  r.no_render = true;
  r.overrides = {"task.hold_s=0.2"};
  return r;
}

TEST(RunScenario, ReturnsWhatItWroteAndPrintsNothing) {
  const fs::path out = fresh_dir("hold");
  int started = 0, ended = 0, progress = 0;
  RunObserver observer;
  observer.task_starting = [&]() -> const std::atomic<bool>* {
    ++started;
    return nullptr;
  };
  observer.task_ended = [&] { ++ended; };
  observer.progress = [&](double, double) { ++progress; };
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const RunResult r = run_scenario(hold(out), observer);
  const std::string printed = testing::internal::GetCapturedStdout();
  const std::string printed_err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "");
  EXPECT_EQ(printed_err, "");
  ASSERT_TRUE(r.ran) << r.error;
  EXPECT_EQ(r.exit_code, kExitOk);
  EXPECT_EQ(r.status, "completed");
  EXPECT_EQ(started, 1);
  EXPECT_EQ(ended, 1);
  EXPECT_GT(progress, 0);
  EXPECT_EQ(r.out_dir, out);
  // The metrics returned are the file's, and the log has a row per cycle (log_every_n_cycles 1).
  std::ifstream file(out / "metrics.json");
  const nlohmann::json on_disk = nlohmann::json::parse(file);
  EXPECT_EQ(on_disk, r.metrics);
  EXPECT_EQ(on_disk["run"]["cycles"].get<long>(), r.cycles);
  EXPECT_EQ(csv_rows(out / "log.csv"), r.cycles);
  // 250 Hz: the sim time is the cycles' count of periods.
  EXPECT_NEAR(r.sim_time_s, static_cast<double>(r.cycles) / 250.0, 1.0 / 250.0 + 1e-9);
  for (const std::string& f : r.files) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
}

TEST(RunScenario, TheCallersStopFlagStopsTheRun) {
  const fs::path out = fresh_dir("stopped");
  std::atomic<bool> stop{true};
  RunObserver observer;
  observer.task_starting = [&stop] { return &stop; };
  const RunResult r = run_scenario(hold(out), observer);
  ASSERT_TRUE(r.ran) << r.error;
  EXPECT_EQ(r.exit_code, kExitInterrupted);
  EXPECT_EQ(r.status, "interrupted");
  EXPECT_EQ(r.metrics["outcome"]["status"], "interrupted");
}

TEST(RunScenario, ABadKeyIsExitTwoNamingItAndNothingIsWritten) {
  const fs::path out = fresh_dir("bad");
  RunRequest request = hold(out);
  request.overrides.push_back("task.home_speed_fraction=7");
  const RunResult r = run_scenario(request);
  EXPECT_FALSE(r.ran);
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.error.find("task.home_speed_fraction"), std::string::npos) << r.error;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CheckScenario, SaysWhatTheTaskRowSaysOfThePlan) {
  const CheckResult force = check_scenario(scenario("irb120_force_step.yaml"), {});
  ASSERT_EQ(force.exit_code, kExitOk) << force.error;
  EXPECT_NE(force.summary.find("force_control on the plate sensor"), std::string::npos)
      << force.summary;
  const CheckResult hold = check_scenario(scenario("irb120_hold.yaml"), {});
  ASSERT_EQ(hold.exit_code, kExitOk) << hold.error;
  EXPECT_NE(hold.summary.find("hold task"), std::string::npos) << hold.summary;
}

}  // namespace
}  // namespace testbed::runner
