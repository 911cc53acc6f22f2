#pragma once
// `testbed sweep plan | run | run-one | submit | collect`: parameter sweeps from a sweep file
// (sweep/sweep_file.h; docs/sweeps.md). Every run is a child `testbed run`
// process with its own run folder under <out>/runs/; before anything starts, every run's
// scenario is checked as `testbed validate` checks one.
#include <filesystem>
#include <string>

#include "sweep/slurm_script.h"

namespace testbed::app {

struct SweepRequest {
  std::filesystem::path sweep_file;
  std::string out_dir;  // --out; empty: the sweep file's out:
  int jobs = 0;         // sweep run --jobs; 0: this machine's cores
  int index = -1;       // sweep run-one --index
  sweep::SlurmOptions slurm;
  bool dry_run = false;  // sweep submit: print the batch script only
};

int sweep_plan_command(const SweepRequest& request);
int sweep_run_command(const SweepRequest& request);
int sweep_run_one_command(const SweepRequest& request);
int sweep_submit_command(const SweepRequest& request);
int sweep_collect_command(const SweepRequest& request);
// `testbed validate SWEEP_FILE`: the file and every run's scenario.
int sweep_validate_command(const std::filesystem::path& sweep_file);

}  // namespace testbed::app
