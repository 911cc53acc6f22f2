#pragma once
// The `testbed run` and `testbed validate` commands (runner/ does the work; these print).
#include <filesystem>
#include <string>
#include <vector>

#include "runner/run_scenario.h"

namespace testbed::app {

// Exit codes of the testbed (docs/command-line.md, "Exit codes"): the library's.
using runner::ExitCode;
using enum runner::ExitCode;
using runner::RunRequest;

int run_command(const RunRequest& request);
int validate_command(const std::filesystem::path& scenario_file,
                     const std::vector<std::string>& overrides);
// (Re)writes report.html and plots/ of a run folder.
int report_command(const std::filesystem::path& run_dir);
// Several runs side by side: comparison.md/.html and plots in out_dir.
int compare_command(const std::vector<std::filesystem::path>& run_dirs,
                    const std::filesystem::path& out_dir);

}  // namespace testbed::app
