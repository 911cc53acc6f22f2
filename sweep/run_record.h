#pragma once
// A sweep run's folder and the marker that says how it ended. The run's own outputs (log.csv,
// metrics.json ...) are those of `testbed run`; beside them the sweep keeps the child's
// stdout/stderr and one marker file, written atomically (a temporary file renamed over it)
// only after the process has exited: a run interrupted or crashed mid-way has no marker and is
// run again, a finished one is never redone.
#include <filesystem>
#include <string>

namespace testbed::sweep {

// <out>/runs/0007: zero-padded so folders sort by index.
std::filesystem::path run_dir(const std::filesystem::path& out_dir, int index);

inline constexpr const char* kFinishedMarker = "sweep_finished.json";
inline constexpr const char* kFailedMarker = "sweep_failed.json";
inline constexpr const char* kStdoutFile = "sweep_stdout.txt";
inline constexpr const char* kStderrFile = "sweep_stderr.txt";

struct RunRecord {
  enum class State { kMissing, kFinished, kFailed };
  State state = State::kMissing;
  int exit_code = -1;
  double wall_s = 0.0;
  std::string message;  // a failed run: the last lines of its stderr
};

RunRecord read_run_record(const std::filesystem::path& dir);
// Writes the marker for `record` (finished or failed) and removes the other one.
void write_run_record(const std::filesystem::path& dir, const RunRecord& record);
// Removes both markers (before a run starts again).
void clear_run_record(const std::filesystem::path& dir);

// The last `lines` lines of a text file (empty if it cannot be read).
std::string last_lines(const std::filesystem::path& file, size_t lines);

// Why a run failed, in words: its metrics.json outcome message when the run wrote one (a safety
// stop, a lost device), else the last lines of its stderr.
std::string failure_message(const std::filesystem::path& run_dir);

}  // namespace testbed::sweep
