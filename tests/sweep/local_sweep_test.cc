// `testbed sweep` end to end on this machine: a 12-run sweep (the four force controllers x 3
// seeds on the 250 Hz step, shortened to 1 s of force control) run with --jobs 2, stopped
// half-way and restarted, with a failing run, collected with runs missing, and a bad override
// key caught before anything runs.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <map>
#include <thread>
#include <vector>

#include "report/csv_table.h"
#include "sweep/run_record.h"
#include "tests/sweep/sweep_test_helpers.h"

namespace testbed::sweep_test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Exit {
  int code = -1;
  std::string output;
};

// Waits at most `timeout` for `pid`; kills it (and fails the test) past that.
int wait_for(pid_t pid, std::chrono::seconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  ADD_FAILURE() << "testbed did not end within " << timeout.count() << " s";
  return -1;
}

Exit run_testbed(const std::vector<std::string>& args, const fs::path& dir,
                 std::chrono::seconds timeout = std::chrono::seconds(300)) {
  const fs::path log = dir / "testbed_output.txt";
  const pid_t pid = start_testbed(args, log);
  if (pid < 0) return {};
  const int code = wait_for(pid, timeout);
  return {code, read_text(log)};
}

// The 12-run sweep in `dir`, its runs in dir/out.
fs::path write_twelve_run_sweep(const fs::path& dir, const std::string& extra_grid = "") {
  return write_file(dir / "twelve.yaml",
                    "base: " + shipped_scenario("irb120_force_step_250hz.yaml") +
                        "\n"
                        "set:\n"
                        "  task.force.control_s: 1.0\n"
                        "grid:\n"
                        "  force_controller.type: [pid, impedance_rls, lqg, mpc]\n"
                        "  seed: {from: 1, to: 3}\n" +
                        extra_grid +
                        "figures:\n"
                        "  settling_2_s: force_control.step.settling_time_2_s\n"
                        "  force_max_N: force.tool_force_max_N\n"
                        "  cycles: run.cycles\n"
                        "out: out\n");
}

int count_markers(const fs::path& out, const char* marker) {
  int n = 0;
  for (int i = 0; i < 64; ++i) n += fs::exists(sweep::run_dir(out, i) / marker) ? 1 : 0;
  return n;
}

TEST(LocalSweep, TwelveRunsCompleteWithTwoJobsAndCollectIntoOneTable) {
  const fs::path dir = fresh_dir("twelve");
  const fs::path file = write_twelve_run_sweep(dir);
  const Exit r = run_testbed({"sweep", "run", file.string(), "--jobs", "2"}, dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("12/12"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ETA"), std::string::npos);
  EXPECT_EQ(count_markers(dir / "out", sweep::kFinishedMarker), 12);

  const Exit c = run_testbed({"sweep", "collect", file.string()}, dir);
  ASSERT_EQ(c.code, 0) << c.output;
  const report::CsvTable t = report::CsvTable::read(dir / "out/results.csv");
  ASSERT_EQ(t.rows(), 12u);
  EXPECT_EQ(t.columns(),
            (std::vector<std::string>{"index", "status", "exit_code", "force_controller.type",
                                      "seed", "settling_2_s", "force_max_N", "cycles"}));
  for (size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(t.column("index")[i], static_cast<double>(i));
    EXPECT_EQ(t.column("exit_code")[i], 0.0);
    EXPECT_EQ(t.column("seed")[i], static_cast<double>(i % 3 + 1));
    // Each run's table row is its own metrics.json.
    const std::string m =
        read_text(sweep::run_dir(dir / "out", static_cast<int>(i)) / "metrics.json");
    EXPECT_NE(m.find("\"cycles\": " + std::to_string(static_cast<long>(t.column("cycles")[i]))),
              std::string::npos);
    // A 5 N step: the peak force is above 5 N and below the 20 N safety limit.
    EXPECT_GT(t.column("force_max_N")[i], 5.0);
    EXPECT_LT(t.column("force_max_N")[i], 20.0);
  }
  const std::string html = read_text(dir / "out/report.html");
  EXPECT_NE(html.find("12 finished, 0 failed, 0 missing"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "out/plots/settling_2_s_vs_seed.png"));
}

TEST(LocalSweep, StoppedHalfWayAndRestartedItDoesOnlyTheRest) {
  const fs::path dir = fresh_dir("resume");
  const fs::path file = write_twelve_run_sweep(dir);
  const fs::path out = dir / "out";
  const pid_t pid =
      start_testbed({"sweep", "run", file.string(), "--jobs", "2"}, dir / "first_output.txt");
  ASSERT_GT(pid, 0);
  // Stop it (as Ctrl-C would, by signal) once 4 runs have finished.
  const auto deadline = Clock::now() + std::chrono::seconds(120);
  while (count_markers(out, sweep::kFinishedMarker) < 4 && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GE(count_markers(out, sweep::kFinishedMarker), 4);
  kill(pid, SIGTERM);
  EXPECT_EQ(wait_for(pid, std::chrono::seconds(60)), 130) << read_text(dir / "first_output.txt");
  const int done_first = count_markers(out, sweep::kFinishedMarker);
  ASSERT_LT(done_first, 12) << "the sweep ended before the signal: make its runs longer";
  // The runs the signal cut short have no marker at all: not finished, not failed.
  EXPECT_EQ(count_markers(out, sweep::kFailedMarker), 0);
  EXPECT_NE(read_text(dir / "first_output.txt").find("stopping"), std::string::npos);
  std::map<int, fs::file_time_type> finished_at;
  for (int i = 0; i < 12; ++i) {
    const fs::path m = sweep::run_dir(out, i) / sweep::kFinishedMarker;
    if (fs::exists(m)) finished_at[i] = fs::last_write_time(sweep::run_dir(out, i) / "log.csv");
  }

  const Exit r = run_testbed({"sweep", "run", file.string(), "--jobs", "2"}, dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find(std::to_string(done_first) + " of 12 runs already finished: skipped"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("12 runs: " + std::to_string(12 - done_first) + " finished now"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(count_markers(out, sweep::kFinishedMarker), 12);
  // Finished runs were not redone: their logs are the ones the first sweep wrote.
  for (const auto& [i, t] : finished_at) {
    EXPECT_EQ(fs::last_write_time(sweep::run_dir(out, i) / "log.csv"), t) << "run " << i;
  }
}

TEST(LocalSweep, AFailingRunIsListedWithItsCodeAndTheOthersComplete) {
  const fs::path dir = fresh_dir("failing");
  // A 5.1 N force limit over a 5 N step passes validation (the step is below the limit) but
  // the step's overshoot (5.2-5.4 N) stops the run: exit 3, a failure here since
  // finished_exit_codes is [0].
  const fs::path file =
      write_file(dir / "failing.yaml", "base: " + shipped_scenario("irb120_force_step_250hz.yaml") +
                                           "\n"
                                           "set: {task.force.control_s: 1.0}\n"
                                           "grid:\n"
                                           "  force_controller.type: [pid, lqg]\n"
                                           "  safety.max_tool_force_N: [20, 5.1]\n"
                                           "figures: {force_max_N: force.tool_force_max_N}\n"
                                           "out: out\n");
  const Exit r = run_testbed({"sweep", "run", file.string(), "--jobs", "2"}, dir);
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_NE(r.output.find("2 finished now, 0 already, 2 failed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("failed: run 0001"), std::string::npos);
  EXPECT_NE(r.output.find("failed: run 0003"), std::string::npos);
  EXPECT_NE(r.output.find("FAILED (exit 3)"), std::string::npos);

  const Exit c = run_testbed({"sweep", "collect", file.string()}, dir);
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_NE(c.output.find("4 runs, 2 finished, 2 failed, 0 missing"), std::string::npos)
      << c.output;
  EXPECT_NE(c.output.find("failed: run 0001 (exit 3)"), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("safety stop"), std::string::npos) << c.output;
  const report::CsvTable t = report::CsvTable::read(dir / "out/results.csv");
  ASSERT_EQ(t.rows(), 4u);
  EXPECT_EQ(t.column("exit_code"), (std::vector<double>{0, 3, 0, 3}));
  EXPECT_GT(t.column("force_max_N")[0], 5.0);
  EXPECT_TRUE(std::isnan(t.column("force_max_N")[1]));  // a failed run has no figures
  EXPECT_NE(read_text(dir / "out/report.html").find("Failed runs"), std::string::npos);

  // Running again retries only the failed runs.
  const Exit again = run_testbed({"sweep", "run", file.string(), "--jobs", "2"}, dir);
  EXPECT_EQ(again.code, 5);
  EXPECT_NE(again.output.find("2 of 4 runs already finished: skipped"), std::string::npos)
      << again.output;
}

TEST(LocalSweep, CollectNamesTheMissingRuns) {
  const fs::path dir = fresh_dir("missing");
  const fs::path file = write_twelve_run_sweep(dir);
  for (const char* index : {"0", "5"}) {
    const Exit one = run_testbed({"sweep", "run-one", file.string(), "--index", index}, dir);
    ASSERT_EQ(one.code, 0) << one.output;
  }
  const Exit c = run_testbed({"sweep", "collect", file.string()}, dir);
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_NE(c.output.find("12 runs, 2 finished, 0 failed, 10 missing"), std::string::npos)
      << c.output;
  EXPECT_NE(c.output.find("missing: 0001, 0002, 0003, 0004, 0006, 0007, 0008, 0009, 0010, 0011"),
            std::string::npos)
      << c.output;
  const report::CsvTable t = report::CsvTable::read(dir / "out/results.csv");
  ASSERT_EQ(t.rows(), 12u);
  EXPECT_EQ(t.column("exit_code")[0], 0.0);
  EXPECT_TRUE(std::isnan(t.column("exit_code")[1]));
  EXPECT_GT(t.column("cycles")[5], 100.0);
  EXPECT_NE(read_text(dir / "out/report.html").find("Missing runs"), std::string::npos);
}

TEST(LocalSweep, ABadOverrideKeyStopsTheSweepBeforeAnyRunNamingItsLine) {
  const fs::path dir = fresh_dir("bad_key");
  const fs::path file = write_twelve_run_sweep(dir, "  control.rate_hzz: [250]\n");
  for (const char* command : {"run", "plan"}) {
    const Exit r = run_testbed({"sweep", command, file.string()}, dir);
    EXPECT_EQ(r.code, 2) << r.output;
    // Line 7 of the sweep file, the key, and the run it was found in.
    EXPECT_NE(r.output.find("twelve.yaml:7:3: control.rate_hzz: run 0000"), std::string::npos)
        << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));  // nothing started
  const Exit v = run_testbed({"validate", file.string()}, dir);
  EXPECT_EQ(v.code, 2) << v.output;
  EXPECT_NE(v.output.find("twelve.yaml:7:3: control.rate_hzz"), std::string::npos) << v.output;
  const Exit index = run_testbed({"sweep", "run-one", file.string(), "--index", "12"}, dir);
  EXPECT_EQ(index.code, 2) << index.output;
}

TEST(LocalSweep, ValidateAcceptsEveryShippedSweep) {
  const fs::path dir = fresh_dir("shipped");
  const std::map<std::string, int> runs = {
      {"force_stiffness.yaml", 200}, {"force_seeds_50hz.yaml", 20}, {"force_seeds_250hz.yaml", 20}};
  int seen = 0;
  for (const auto& f : fs::directory_iterator(fs::path(TESTBED_SOURCE_DIR) / "scenarios/sweeps")) {
    const std::string name = f.path().filename().string();
    ASSERT_TRUE(runs.count(name)) << name << ": a shipped sweep this test does not know";
    const Exit r = run_testbed({"validate", f.path().string()}, dir);
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find(std::to_string(runs.at(name)) + " runs, every scenario valid"),
              std::string::npos)
        << r.output;
    ++seen;
  }
  EXPECT_EQ(seen, 3);
}

}  // namespace
}  // namespace testbed::sweep_test
