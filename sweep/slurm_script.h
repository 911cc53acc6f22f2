#pragma once
// The Slurm batch script of a sweep: one array job, task i running
// `testbed sweep run-one FILE --index i` into the same run folders as the local mode (a
// shared file system is assumed, as on any cluster's home or scratch).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace testbed::sweep {

struct SlurmOptions {
  std::string partition;  // empty: the cluster's default
  std::string time;       // per task, Slurm's format ("10:00"); empty: the partition's default
  int max_parallel = 0;   // %K on the array; 0: no limit
};

struct SlurmScriptInput {
  std::string job_name;
  std::filesystem::path testbed_binary;  // absolute
  std::filesystem::path sweep_file;      // absolute
  std::filesystem::path out_dir;         // absolute; passed as --out so tasks agree on it
  std::filesystem::path log_dir;         // where Slurm writes each task's output
  std::vector<int> indices;              // the runs to do (those not finished yet)
};

// "0-4,7,9-11": runs of consecutive indices as ranges, as --array takes them.
std::string array_ranges(const std::vector<int>& sorted_indices);

std::string slurm_batch_script(const SlurmScriptInput& input, const SlurmOptions& options);

}  // namespace testbed::sweep
