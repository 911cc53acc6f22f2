#pragma once
// One run folder loaded for reporting: metrics.json (required) plus the optional logs.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "report/csv_table.h"
#include "report/metrics.h"

namespace testbed::report {

struct RunData {
  std::filesystem::path dir;
  nlohmann::json metrics;
  std::vector<FlatMetric> flat;  // metrics flattened to dotted keys
  std::optional<CsvTable> log;   // log.csv, if present
  std::optional<CsvTable> ink;   // ink.csv, if present
  std::string scenario;          // metrics "scenario", or "?" when unnamed
  std::string folder;            // the run folder's own name

  // "<scenario> (<folder>)": how tables and legends name the run.
  std::string name() const { return scenario + " (" + folder + ")"; }
};

// Throws std::runtime_error naming the path if `dir` is not a folder or has no metrics.json,
// or if a present file cannot be parsed. Missing log.csv/ink.csv are not errors: a run that
// aborted early still has metrics worth showing.
RunData load_run(const std::filesystem::path& dir);

}  // namespace testbed::report
