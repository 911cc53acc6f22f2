#pragma once
// `testbed sweep collect`: one table of every run (its swept values, how it ended and the
// collected figures from its metrics.json) and a report page with a plot of each figure
// against each numeric swept key. CSV only: Debian 12 packages no Arrow/Parquet library for
// C++ (libarrow-dev is not in bookworm), and CSV opens in every tool a lab uses.
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/sweep_file.h"
#include "sweep/sweep_plan.h"

namespace testbed::sweep {

struct FailedRun {
  int index = 0;
  int exit_code = 0;
  std::string message;
};

struct CollectSummary {
  int finished = 0;
  std::vector<FailedRun> failed;
  std::vector<int> missing;      // no marker: never run, or interrupted
  std::filesystem::path table;   // results.csv
  std::filesystem::path report;  // report.html
};

CollectSummary collect_sweep(const SweepFile& sweep, const std::vector<SweepRun>& runs,
                             const std::filesystem::path& out_dir);

}  // namespace testbed::sweep
