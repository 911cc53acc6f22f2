#pragma once
// Runs a sweep's runs on this machine: each run one child process (the testbed binary's
// `run` command) with its own run folder, `jobs` at a time. A run whose process exits with
// one of the finished exit codes gets its finished marker (run_record.h); any other exit is
// recorded as failed with its code and the last lines of its stderr, and the others go on.
// Runs already finished are skipped, so running again after Ctrl-C or a crash does only what
// is left. SIGINT/SIGTERM/SIGHUP stop the sweep: the children's process groups get SIGTERM
// (they stop their loop and exit 130), are waited for (bounded, then SIGKILL) and get no
// marker; so does an exception out of the runner. Each child dies with the sweep however that
// ends (SIGKILL included: child_process/tied_child.h) and holds its run folder's lock
// (run_lock.h) for its whole life, so a rerun never starts an index whose process is alive.
#include <filesystem>
#include <string>
#include <vector>

namespace testbed::sweep {

struct RunJob {
  int index = 0;
  std::vector<std::string> argv;  // argv[0]: the executable
  std::filesystem::path dir;      // the run folder; stdout/stderr go to files in it
  std::string label;              // for the progress lines
};

struct LocalRunOptions {
  int jobs = 1;
  std::vector<int> finished_exit_codes = {0};
  double child_stop_timeout_s = 10.0;  // after SIGTERM, before SIGKILL
  // How long a run whose folder another process holds is waited for before it is left (not
  // started). That process is most likely a run of an earlier sweep killed with -9: it got
  // SIGTERM when that sweep died and ends within its own stop time.
  double held_wait_s = 30.0;
};

struct LocalRunSummary {
  int total = 0;
  int skipped = 0;  // already finished before this call
  int finished = 0;
  std::vector<int> failed;  // indices
  std::vector<int> held;    // not started: their folders stayed held by another process
  bool interrupted = false;
  double wall_s = 0.0;
};

LocalRunSummary run_locally(const std::vector<RunJob>& jobs, const LocalRunOptions& options);

}  // namespace testbed::sweep
