// A sweep's runs end with the sweep however it ends (SIGKILL included), a rerun never starts a
// run whose folder a live process still holds, and an error out of the runner stops its
// children. Real processes: `testbed sweep run` with runs that hold a mock arm in real time
// (they last as long as they are told), and /bin/sh for the runner on its own.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <optional>
#include <thread>

#include "sweep/local_runner.h"
#include "sweep/run_lock.h"
#include "sweep/run_record.h"
#include "tests/child_process/process_watch.h"
#include "tests/sweep/sweep_test_helpers.h"

namespace testbed::sweep_test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using std::chrono::seconds;

using process_watch::exit_of;

// A sweep of `runs` holds of the UR5 on a real-time mock arm, `hold_s` each.
fs::path write_hold_sweep(const fs::path& dir, double hold_s, int runs) {
  write_file(dir / "hold.yaml",
             "name: sweep_hold\ncell: ur5_draw\nduration_s: " + std::to_string(hold_s + 30) +
                 "\ntask: {type: hold, hold_s: " + std::to_string(hold_s) +
                 "}\ndevices:\n  arm: {backend: mock_rt}\n"
                 "  tool_force: {backend: mock, mock: {force_N: [0, 0, 1.5]}}\n"
                 "outputs: {render: {enabled: false}}\n");
  return write_file(dir / "holds.yaml",
                    "base: " + (dir / "hold.yaml").string() + "\ngrid:\n  seed: {from: 1, to: " +
                        std::to_string(runs) + "}\nfigures:\n  cycles: run.cycles\nout: out\n");
}

bool has_marker(const fs::path& run) {
  return fs::exists(run / sweep::kFinishedMarker) || fs::exists(run / sweep::kFailedMarker);
}

TEST(SweepChildren, RunsEndWhenTheSweepIsKilled) {
  const fs::path dir = fresh_dir("killed");
  const fs::path file = write_hold_sweep(dir, 120.0, 2);
  const pid_t sweep =
      start_testbed({"sweep", "run", file.string(), "--jobs", "2"}, dir / "sweep_output.txt");
  ASSERT_GT(sweep, 0);
  const std::vector<pid_t> runs = process_watch::wait_for_children(sweep, 2, seconds(60));
  ASSERT_EQ(runs.size(), 2u) << read_text(dir / "sweep_output.txt");
  // Both runs holding (their logs growing) before the sweep dies: the orphans are real runs.
  const auto deadline = Clock::now() + seconds(60);
  while (Clock::now() < deadline && !(fs::exists(dir / "out/runs/0000/log.csv") &&
                                      fs::exists(dir / "out/runs/0001/log.csv"))) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(sweep, SIGKILL);
  EXPECT_EQ(exit_of(sweep, seconds(10)), 128 + SIGKILL);
  // The parent-death signal (SIGTERM): each run stops its loop safely and ends by itself.
  const std::optional<double> ended_s = process_watch::wait_until_ended(runs, seconds(20));
  for (const pid_t p : runs) {
    if (!process_watch::has_ended(p)) kill(p, SIGKILL);  // not left behind by a failure
  }
  ASSERT_TRUE(ended_s) << "a run outlived its sweep";
  std::printf("the sweep's runs ended %.2f s after its SIGKILL\n", *ended_s);
  // Not finished, not failed: a rerun does them again.
  EXPECT_FALSE(has_marker(dir / "out/runs/0000"));
  EXPECT_FALSE(has_marker(dir / "out/runs/0001"));
  fs::remove_all(dir);
}

TEST(SweepChildren, ARerunWaitsForARunFolderThatALiveProcessHolds) {
  const fs::path dir = fresh_dir("held");
  const fs::path file = write_hold_sweep(dir, 0.3, 2);
  const fs::path held_run = sweep::run_dir(dir / "out", 1);
  fs::create_directories(held_run);
  // This process stands for a run of an earlier sweep that is still alive.
  std::optional<sweep::RunFolderLock> lock = sweep::RunFolderLock::try_take(held_run);
  ASSERT_TRUE(lock);
  lock->record_holder(getpid());
  const fs::path output = dir / "sweep_output.txt";
  const pid_t sweep = start_testbed({"sweep", "run", file.string(), "--jobs", "2"}, output);
  ASSERT_GT(sweep, 0);
  // The sweep says the folder is held as soon as it comes to run 1 (at its start, with two
  // jobs); the lock is let go right after, well inside the sweep's 30 s wait for a held
  // folder, however slow the machine.
  const std::string held_message =
      "run 0001: its folder is held by another process (pid " + std::to_string(getpid());
  const auto deadline = Clock::now() + seconds(60);
  while (read_text(output).find(held_message) == std::string::npos && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_NE(read_text(output).find(held_message), std::string::npos) << read_text(output);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  // Run 1 is not started while its folder is held: nothing in it but the lock file.
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(held_run)) files.push_back(e.path().filename());
  EXPECT_EQ(files, std::vector<std::string>{sweep::kRunLockFile});
  // Let go: the sweep runs it now and finishes.
  lock.reset();
  EXPECT_EQ(exit_of(sweep, seconds(120)), 0) << read_text(output);
  EXPECT_TRUE(fs::exists(held_run / sweep::kFinishedMarker));
  EXPECT_TRUE(fs::exists(held_run / "log.csv"));
  fs::remove_all(dir);
}

sweep::RunJob shell_job(int index, const fs::path& dir, const std::string& script) {
  sweep::RunJob job;
  job.index = index;
  job.dir = dir;
  job.label = "job " + std::to_string(index);
  job.argv = {"/bin/sh", "-c", script};
  return job;
}

TEST(RunLocally, AFolderStillHeldAfterTheWaitIsLeftUntouchedAndReported) {
  const fs::path dir = fresh_dir("held_lib");
  const fs::path run = dir / "runs/0000";
  fs::create_directories(run);
  // The marker of an earlier failure: the holder's to replace, not ours.
  write_file(run / sweep::kFailedMarker, R"({"exit_code": 3, "message": "old", "wall_s": 1})");
  std::optional<sweep::RunFolderLock> lock = sweep::RunFolderLock::try_take(run);
  ASSERT_TRUE(lock);
  const std::vector<sweep::RunJob> jobs = {
      shell_job(0, run, "echo ran > '" + (run / "ran.txt").string() + "'")};
  sweep::LocalRunOptions options;
  options.held_wait_s = 0.5;
  const sweep::LocalRunSummary held = sweep::run_locally(jobs, options);
  EXPECT_EQ(held.held, std::vector<int>{0});
  EXPECT_TRUE(held.failed.empty());
  EXPECT_EQ(held.finished, 0);
  EXPECT_GE(held.wall_s, 0.5);
  EXPECT_FALSE(fs::exists(run / "ran.txt"));
  EXPECT_FALSE(fs::exists(run / sweep::kStdoutFile));
  EXPECT_EQ(read_text(run / sweep::kFailedMarker),
            R"({"exit_code": 3, "message": "old", "wall_s": 1})");

  lock.reset();
  const sweep::LocalRunSummary free = sweep::run_locally(jobs, options);
  EXPECT_EQ(free.finished, 1);
  EXPECT_TRUE(free.held.empty());
  EXPECT_EQ(read_text(run / "ran.txt"), "ran\n");
  EXPECT_EQ(sweep::read_run_record(run).state, sweep::RunRecord::State::kFinished);
  fs::remove_all(dir);
}

TEST(RunLocally, AnErrorOutOfTheRunnerStopsTheRunsItStarted) {
  const fs::path dir = fresh_dir("throws");
  // The second run's folder cannot be made (a file is in the way) once the first is running.
  write_file(dir / "in_the_way", "");
  const std::vector<sweep::RunJob> jobs = {shell_job(0, dir / "runs/0000", "exec sleep 60"),
                                           shell_job(1, dir / "in_the_way/0001", "true")};
  sweep::LocalRunOptions options;
  options.jobs = 2;
  options.child_stop_timeout_s = 5.0;
  const auto t0 = Clock::now();
  EXPECT_THROW(sweep::run_locally(jobs, options), std::exception);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  // The lock file names the first run's process; it has been stopped and reaped.
  const pid_t sleeper = sweep::run_folder_holder(dir / "runs/0000");
  ASSERT_GT(sleeper, 0);
  const bool ended = process_watch::has_ended(sleeper);
  if (!ended) kill(sleeper, SIGKILL);
  EXPECT_TRUE(ended) << "the run outlived the runner's error";
  EXPECT_LT(s, 5.0);  // SIGTERM ends a sleep at once; not the SIGKILL after the timeout
  fs::remove_all(dir);
}

}  // namespace
}  // namespace testbed::sweep_test
