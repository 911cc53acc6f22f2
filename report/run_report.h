#pragma once
// The report of one run folder, for a person to read in a browser.
#include <filesystem>

namespace testbed::report {

// Writes into `run_dir`:
//   plots/<name>.png and plots/<name>.svg   the run plots (see run_plots.h)
//   report.html                              metrics table, plots, paper.png, <camera>.mp4
//                                            videos and a few frames/<camera>/*.png stills,
//                                            all by relative links
// Returns the path of report.html. Throws std::runtime_error naming the path if the folder or
// its metrics.json is missing or unreadable.
std::filesystem::path write_run_report(const std::filesystem::path& run_dir);

}  // namespace testbed::report
