#include "sweep/local_runner.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <thread>

#include "sweep/run_record.h"
#include "sweep/sweep_progress.h"

namespace testbed::sweep {

namespace fs = std::filesystem;

namespace {

std::atomic<int> g_stop_signal{0};
extern "C" void on_stop_signal(int sig) { g_stop_signal.store(sig); }

// SIGINT/SIGTERM handlers for the runner's lifetime; the previous ones come back after.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal.store(0);
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

struct Running {
  const RunJob* job;
  std::chrono::steady_clock::time_point start;
};

// Starts `job` with its stdout and stderr in files of its folder; -1 if fork fails.
pid_t start_child(const RunJob& job) {
  fs::create_directories(job.dir);
  clear_run_record(job.dir);
  const std::string out = (job.dir / kStdoutFile).string();
  const std::string err = (job.dir / kStderrFile).string();
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // Child: only async-signal-safe calls until exec.
  const int out_fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err_fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out_fd >= 0) dup2(out_fd, STDOUT_FILENO);
  if (err_fd >= 0) dup2(err_fd, STDERR_FILENO);
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  execv(argv[0], argv.data());
  _exit(127);  // the shell's "command not found"
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);  // the shell's convention
  return -1;
}

}  // namespace

LocalRunSummary run_locally(const std::vector<RunJob>& jobs, const LocalRunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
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
  size_t next = 0;
  const auto finished_code = [&](int code) {
    return std::find(options.finished_exit_codes.begin(), options.finished_exit_codes.end(),
                     code) != options.finished_exit_codes.end();
  };

  // Polls rather than blocks in waitpid: a stop signal is then seen within one period even if
  // it lands between the check and the wait.
  constexpr auto kPoll = std::chrono::milliseconds(20);
  while ((next < todo.size() || !running.empty()) && g_stop_signal.load() == 0) {
    while (running.size() < static_cast<size_t>(jobs_at_once) && next < todo.size()) {
      const RunJob& job = *todo[next++];
      const pid_t pid = start_child(job);
      if (pid < 0) {
        RunRecord r{RunRecord::State::kFailed, -1, 0.0, "fork failed"};
        write_run_record(job.dir, r);
        summary.failed.push_back(job.index);
        progress.run_ended(job.index, job.label, false, -1, 0.0, static_cast<int>(running.size()));
        continue;
      }
      running[pid] = {&job, std::chrono::steady_clock::now()};
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(kPoll);
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not ours
    const RunJob& job = *it->second.job;
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.start).count();
    running.erase(it);
    const int code = exit_code_of(status);
    // A run that ended because the same Ctrl-C reached it (the terminal signals the whole
    // process group) is not a failure: no marker, it runs again next time.
    if (g_stop_signal.load() != 0) break;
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
    for (const auto& [pid, r] : running) kill(pid, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration<double>(options.child_stop_timeout_s);
    while (!running.empty() && std::chrono::steady_clock::now() < deadline) {
      const pid_t pid = waitpid(-1, nullptr, WNOHANG);
      if (pid > 0) {
        running.erase(pid);
      } else {
        std::this_thread::sleep_for(kPoll);
      }
    }
    for (const auto& [pid, r] : running) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace testbed::sweep
