#include "sweep/slurm_script.h"

#include <fmt/format.h>

namespace testbed::sweep {

namespace {

// Single quotes for the shell (paths may hold spaces).
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string array_ranges(const std::vector<int>& sorted_indices) {
  std::string s;
  for (size_t i = 0; i < sorted_indices.size();) {
    size_t j = i;
    while (j + 1 < sorted_indices.size() && sorted_indices[j + 1] == sorted_indices[j] + 1) ++j;
    if (!s.empty()) s += ",";
    s += j == i ? fmt::format("{}", sorted_indices[i])
                : fmt::format("{}-{}", sorted_indices[i], sorted_indices[j]);
    i = j + 1;
  }
  return s;
}

std::string slurm_batch_script(const SlurmScriptInput& in, const SlurmOptions& options) {
  std::string s = "#!/bin/bash\n";
  s += fmt::format("# Written by `testbed sweep submit {}`: one array task per run.\n",
                   in.sweep_file.string());
  s += fmt::format("#SBATCH --job-name={}\n", in.job_name);
  s += fmt::format("#SBATCH --array={}{}\n", array_ranges(in.indices),
                   options.max_parallel > 0 ? fmt::format("%{}", options.max_parallel) : "");
  // One core per run: the simulation is single-threaded.
  s += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  s += fmt::format("#SBATCH --output={}\n", (in.log_dir / "task_%A_%a.out").string());
  if (!options.partition.empty()) s += fmt::format("#SBATCH --partition={}\n", options.partition);
  if (!options.time.empty()) s += fmt::format("#SBATCH --time={}\n", options.time);
  s += fmt::format("exec {} sweep run-one {} --out {} --index \"$SLURM_ARRAY_TASK_ID\"\n",
                   quoted(in.testbed_binary.string()), quoted(in.sweep_file.string()),
                   quoted(in.out_dir.string()));
  return s;
}

}  // namespace testbed::sweep
