#include "report/run_data.h"

#include <fmt/format.h>

#include <stdexcept>

namespace testbed::report {

RunData load_run(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw std::runtime_error(fmt::format("{}: run folder does not exist", dir.string()));
  }
  const fs::path metrics_file = dir / "metrics.json";
  if (!fs::is_regular_file(metrics_file, ec)) {
    throw std::runtime_error(
        fmt::format("{}: no metrics.json in run folder", metrics_file.string()));
  }
  RunData run;
  run.dir = dir;
  run.metrics = load_metrics(metrics_file);
  run.flat = flatten_metrics(run.metrics);
  const auto scenario = run.metrics.find("scenario");
  run.scenario = scenario != run.metrics.end() && scenario->is_string()
                     ? scenario->get<std::string>()
                     : std::string("?");
  // "runs/r1/" has an empty filename(); the normalised path without the slash has it.
  fs::path normal = fs::absolute(dir, ec).lexically_normal();
  if (normal.filename().empty()) normal = normal.parent_path();
  run.folder = normal.filename().string();
  if (fs::is_regular_file(dir / "log.csv", ec)) run.log = CsvTable::read(dir / "log.csv");
  if (fs::is_regular_file(dir / "ink.csv", ec)) run.ink = CsvTable::read(dir / "ink.csv");
  return run;
}

}  // namespace testbed::report
