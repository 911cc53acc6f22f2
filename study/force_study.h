#pragma once
// Seed 2's whole evaluation in sim, as many runs of the library API (runner/run_scenario.h):
//   1. the closed-loop identification experiment (random force steps, PID) and the ARX/ARMAX
//      order search on its record -> <out>/identification/
//   2. the 0 -> 5 N step with each controller at 50 Hz (thesis Table 3.1 conditions: noise
//      variance 0.01 N^2, one sample of delay); LQG and MPC designed on the identified ARX model
//   3. the same at 250 Hz (ABB EGM), the 0.1 Hz square wave, and a 10x span of contact stiffness
//      with unchanged gains
//   4. <out>/report.html, force_table.md/.csv, step_overlay and rls_convergence plots.
// Every run is an ordinary run folder (<out>/runs/<name>/) with its own report.
#include <filesystem>
#include <functional>
#include <string>

#include "runner/run_scenario.h"

namespace testbed::study {

struct ForceStudyRequest {
  std::filesystem::path scenarios_dir = "scenarios";
  std::filesystem::path out_dir = "renders/force_study";
};

// What the caller hears (every member may be empty) and how each run is run (empty: the library
// call, runner::run_scenario, returning its exit code).
struct ForceStudyObserver {
  std::function<void(const std::string& line)> progress;  // what was found, run by run
  std::function<void(const std::string& line)> error;
  std::function<void(const std::filesystem::path& file)> wrote;  // the report's files
  std::function<int(const runner::RunRequest& run)> run;
};

// The study's exit code (runner::ExitCode): 0, or the first failed run's, or 2/4 for bad input
// and a failed identification or report.
int run_force_study(const ForceStudyRequest& request, const ForceStudyObserver& observer = {});

}  // namespace testbed::study
