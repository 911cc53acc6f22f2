#pragma once
// The `testbed run` and `testbed validate` commands.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace testbed::app {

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
  std::vector<std::string> overrides;  // --set key.path=value
  std::string out_dir;                 // --out; empty: the scenario's outputs.dir
  bool no_render = false;
  std::optional<int64_t> seed;
};

int run_command(const RunRequest& request);
int validate_command(const std::filesystem::path& scenario_file,
                     const std::vector<std::string>& overrides);
// (Re)writes report.html and plots/ of a run folder.
int report_command(const std::filesystem::path& run_dir);
// Several runs side by side: comparison.md/.html and plots in out_dir.
int compare_command(const std::vector<std::filesystem::path>& run_dirs,
                    const std::filesystem::path& out_dir);

}  // namespace testbed::app
