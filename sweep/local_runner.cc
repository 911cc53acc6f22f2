#include "sweep/local_runner.h"

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <thread>

#include "child_process/tied_child.h"
#include "sweep/run_lock.h"
#include "sweep/run_record.h"
#include "sweep/sweep_progress.h"

namespace testbed::sweep {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::atomic<int> g_stop_signal{0};
extern "C" void on_stop_signal(int sig) { g_stop_signal.store(sig); }

// SIGINT/SIGTERM/SIGHUP handlers for the runner's lifetime; the previous ones come back after.
// SIGHUP: the terminal closed; the runs are stopped as for Ctrl-C, not left behind.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal.store(0);
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
    sigaction(SIGHUP, &sa, &old_hup_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    sigaction(SIGHUP, &old_hup_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{}, old_hup_{};
};

struct Running {
  const RunJob* job;
  Clock::time_point start;
  RunFolderLock lock;  // ours too until the marker is written, then released
};

// A run whose folder another live process holds (a run of an earlier sweep that is stopping).
struct Held {
  const RunJob* job;
  Clock::time_point since, next_try;
};

// Starts `job` (its folder's lock taken) with its stdout and stderr in files of its folder and
// the lock inherited. Tied to this thread (child_process/tied_child.h): run_locally reaps every
// child before it returns, on every path, so the thread outlives them.
pid_t start_child(const RunJob& job, const RunFolderLock& lock) {
  clear_run_record(job.dir);
  child_process::TiedChildSpec spec;
  spec.argv = job.argv;
  spec.stdout_file = (job.dir / kStdoutFile).string();
  spec.stderr_file = (job.dir / kStderrFile).string();
  spec.inherited_fds = {lock.fd()};
  return child_process::spawn_tied_child(spec);
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);  // the shell's convention
  return -1;
}

// One of ours that has exited, reaped; only our own pids are waited for (the caller's other
// children are not ours to reap).
std::optional<std::pair<pid_t, int>> reap_one(const std::map<pid_t, Running>& running) {
  for (const auto& [pid, r] : running) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return std::pair{pid, status};
  }
  return std::nullopt;
}

// SIGTERM to every run's process group (they stop their loop and exit 130), a bounded wait,
// then SIGKILL. No markers: these runs run again next time. Never throws (a destructor's).
void stop_children(std::map<pid_t, Running>& running, double timeout_s) noexcept {
  if (running.empty()) return;
  for (const auto& [pid, r] : running) child_process::signal_child_group(pid, SIGTERM);
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (!running.empty() && Clock::now() < deadline) {
    if (const auto ended = reap_one(running)) {
      running.erase(ended->first);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  for (const auto& [pid, r] : running) {
    child_process::signal_child_group(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  running.clear();
}

// Stops the children on any way out of run_locally, an exception included.
class ChildrenGuard {
 public:
  ChildrenGuard(std::map<pid_t, Running>& running, double timeout_s)
      : running_(running), timeout_s_(timeout_s) {}
  ~ChildrenGuard() { stop_children(running_, timeout_s_); }
  ChildrenGuard(const ChildrenGuard&) = delete;
  ChildrenGuard& operator=(const ChildrenGuard&) = delete;

 private:
  std::map<pid_t, Running>& running_;
  double timeout_s_;
};

}  // namespace

LocalRunSummary run_locally(const std::vector<RunJob>& jobs, const LocalRunOptions& options) {
  const auto t0 = Clock::now();
  LocalRunSummary summary;
  summary.total = static_cast<int>(jobs.size());
  std::vector<const RunJob*> todo;
  for (const RunJob& j : jobs) {
    if (read_run_record(j.dir).state == RunRecord::State::kFinished) {
      ++summary.skipped;
    } else {
      todo.push_back(&j);
    }
  }
  if (summary.skipped > 0) {
    fmt::print("{} of {} runs already finished: skipped\n", summary.skipped, summary.total);
  }
  SweepProgress progress(summary.total, summary.skipped, static_cast<int>(todo.size()));
  const StopSignals signals;
  const int jobs_at_once = std::max(1, options.jobs);
  std::map<pid_t, Running> running;
  const ChildrenGuard guard(running, options.child_stop_timeout_s);
  std::deque<Held> held;
  size_t next = 0;
  const auto finished_code = [&](int code) {
    return std::find(options.finished_exit_codes.begin(), options.finished_exit_codes.end(),
                     code) != options.finished_exit_codes.end();
  };
  const auto record_failure = [&](const RunJob& job, int code, const std::string& message) {
    write_run_record(job.dir, RunRecord{RunRecord::State::kFailed, code, 0.0, message});
    summary.failed.push_back(job.index);
    progress.run_ended(job.index, job.label, false, code, 0.0, static_cast<int>(running.size()));
  };
  constexpr auto kHeldRetry = std::chrono::milliseconds(250);
  const auto held_wait = std::chrono::duration<double>(options.held_wait_s);

  // Takes the job's folder and starts it; a folder held by another process waits in `held`
  // (retried, bounded by held_wait_s) and is left untouched meanwhile.
  const auto try_start = [&](const RunJob& job, std::optional<Clock::time_point> held_since) {
    fs::create_directories(job.dir);
    std::optional<RunFolderLock> lock = RunFolderLock::try_take(job.dir);
    const auto now = Clock::now();
    if (!lock) {
      const pid_t holder_pid = run_folder_holder(job.dir);
      const std::string holder =
          holder_pid > 0 ? fmt::format("pid {}", holder_pid) : std::string("unknown pid");
      if (!held_since) {
        fmt::print(stderr,
                   "sweep: run {:04d}: its folder is held by another process ({}, a run of an "
                   "earlier sweep still stopping?): waiting up to {:g} s\n",
                   job.index, holder, options.held_wait_s);
        held_since = now;
      }
      if (now - *held_since >= held_wait) {
        fmt::print(stderr,
                   "sweep: run {:04d} not started: its folder {} is still held ({}) after {:g} "
                   "s; run the sweep again once that process has ended\n",
                   job.index, job.dir.string(), holder, options.held_wait_s);
        summary.held.push_back(job.index);
      } else {
        held.push_back({&job, *held_since, now + kHeldRetry});
      }
      return;
    }
    // Another sweep may have finished it while we waited for its folder.
    if (held_since && read_run_record(job.dir).state == RunRecord::State::kFinished) {
      ++summary.skipped;
      return;
    }
    pid_t pid = -1;
    try {
      pid = start_child(job, *lock);
    } catch (const std::system_error& e) {  // fork failed, or the binary cannot be executed
      const int err = e.code().value();     // the shell's codes for "cannot execute"
      return record_failure(job, err == ENOENT ? 127 : err == EACCES ? 126 : -1, e.what());
    }
    lock->record_holder(pid);
    running.emplace(pid, Running{&job, now, std::move(*lock)});
  };

  // Polls rather than blocks in waitpid: a stop signal is then seen within one period even if
  // it lands between the check and the wait.
  constexpr auto kPoll = std::chrono::milliseconds(20);
  while ((next < todo.size() || !running.empty() || !held.empty()) && g_stop_signal.load() == 0) {
    while (running.size() < static_cast<size_t>(jobs_at_once)) {
      if (next < todo.size()) {
        try_start(*todo[next++], std::nullopt);
      } else if (!held.empty() && held.front().next_try <= Clock::now()) {
        const Held h = held.front();
        held.pop_front();
        try_start(*h.job, h.since);
      } else {
        break;
      }
    }
    const auto ended = reap_one(running);
    if (!ended) {
      std::this_thread::sleep_for(kPoll);
      continue;
    }
    const auto it = running.find(ended->first);
    const RunJob& job = *it->second.job;
    const double wall_s = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    const int code = exit_code_of(ended->second);
    // A run that ended because of the same stop (a signal to the whole session, a shutdown)
    // is not a failure: no marker, it runs again next time.
    if (g_stop_signal.load() != 0) {
      running.erase(it);
      break;
    }
    // Reaped: out of `running` before anything that may throw (the guard must not signal a
    // reaped pid), but the folder's lock kept until its marker is written.
    const RunFolderLock lock = std::move(it->second.lock);
    running.erase(it);
    const bool ok = finished_code(code);
    RunRecord r{ok ? RunRecord::State::kFinished : RunRecord::State::kFailed, code, wall_s,
                ok ? "" : failure_message(job.dir)};
    write_run_record(job.dir, r);
    if (ok) {
      ++summary.finished;
    } else {
      summary.failed.push_back(job.index);
    }
    progress.run_ended(job.index, job.label, ok, code, wall_s, static_cast<int>(running.size()));
  }

  if (g_stop_signal.load() != 0) {
    summary.interrupted = true;
    fmt::print(stderr, "sweep: stopping ({} runs in progress get SIGTERM; they will run again)\n",
               running.size());
    stop_children(running, options.child_stop_timeout_s);
  }
  summary.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return summary;
}

}  // namespace testbed::sweep
