#pragma once
// The testbed as a library: one call runs a scenario and returns its result (outcome, exit code,
// metrics, the run folder and its files). `testbed run` calls it (and so do the console and the
// sweep runner, through their `testbed run` children); so will the Python bindings. Nothing is
// printed here: what the user should be told goes through RunObserver.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace testbed::runner {

// Exit codes of the testbed (docs/command-line.md, "Exit codes").
enum ExitCode : int {
  kExitOk = 0,
  kExitBadInput = 2,
  kExitSafetyStop = 3,
  kExitHardwareFault = 4,
  kExitRunsFailed = 5,     // testbed sweep run: some runs failed (listed), the others finished
  kExitIoError = 6,        // a file of the run could not be written: the motion was stopped
  kExitInterrupted = 130,  // Ctrl-C / SIGTERM: the shell's convention
};

struct RunRequest {
  std::filesystem::path scenario_file;
  std::vector<std::string> overrides;  // key.path=value, as --set
  std::string out_dir;                 // empty: the scenario's outputs.dir, else renders/<name>
  bool no_render = false;
  std::optional<int64_t> seed;  // overrides the scenario's seed
};

// What a caller hears while the run goes on. Every member may be left empty.
struct RunObserver {
  enum class Level { note, warning, error };
  // A line for the user ("note: ...", "warning: ...", "error: ..." as the level says).
  std::function<void(Level level, const std::string& text)> message;
  // The task is about to move the robot: the stop flag its loops watch each cycle (a Ctrl-C
  // handler's), or null. Asked once; task_ended is called when the motion is over.
  std::function<const std::atomic<bool>*()> task_starting;
  std::function<void()> task_ended;
  std::function<void(double t_s, double expected_end_s)> progress;
  // The teach step (parallel_lines, teach_in_freedrive): true once the operator pressed Enter
  // (never blocks), and where the instructions go.
  std::function<bool()> operator_confirmed;
  std::ostream* operator_prompts = nullptr;
};

struct RunResult {
  int exit_code = kExitOk;
  bool ran = false;   // the task ran and the outputs were written (else: `error`)
  std::string error;  // why the run did not start or stopped early (without "error: ")
  std::string scenario_name;
  std::string status;   // completed, safety_stop, hardware_fault, interrupted, io_error
  std::string message;  // the outcome's message
  double sim_time_s = 0.0;
  long cycles = 0;
  double wall_time_s = 0.0;
  nlohmann::json metrics;  // as written to metrics.json
  std::filesystem::path out_dir;
  std::vector<std::string> files;  // what the run folder holds, in the order a user reads them
  // The renders (none: render_frames_per_camera < 0).
  std::vector<std::string> cameras;
  int render_frames_per_camera = -1;
  int png_stills_per_camera = 0;
  bool png_stills = false;
};

RunResult run_scenario(const RunRequest& request, const RunObserver& observer = {});

// `testbed validate`: the scenario loaded and checked as a run would be, nothing moved.
struct CheckResult {
  int exit_code = kExitOk;
  std::string error;    // the ScenarioError (file, line, key, what)
  std::string summary;  // "<cell> cell, <task> ..." when it is fine
};
CheckResult check_scenario(const std::filesystem::path& scenario_file,
                           const std::vector<std::string>& overrides);

}  // namespace testbed::runner
