#pragma once
// Submitting a sweep's batch script to Slurm: `sbatch --parsable SCRIPT`, sbatch found on PATH
// and run as a child tied to this process (it dies with it, in its own group), its output read
// with a deadline: sbatch retries for minutes when the controller is down, and a submit that
// hangs is killed with whatever it started.
#include <filesystem>
#include <string>

namespace testbed::sweep {

struct SubmitResult {
  bool submitted = false;
  std::string job_id;  // what --parsable prints before any ";cluster"
  std::string output;  // sbatch's stdout and stderr, trailing newlines removed
  std::string error;   // why it was not submitted (empty when it was)
};

SubmitResult submit_batch_script(const std::filesystem::path& script_file, double timeout_s = 60.0,
                                 const std::string& sbatch = "sbatch");

}  // namespace testbed::sweep
