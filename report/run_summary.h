#pragma once
// The top of a run's report.html: what a reader came for, first. The outcome; the task's
// headline figures against their targets with a pass/fail mark; the main plot; the paper (or
// the force trace); the video; the stills as a strip. The full metrics table comes after it.
#include <filesystem>
#include <string>
#include <vector>

#include "report/run_data.h"
#include "report/run_plots.h"

namespace testbed::report {

struct Headline {
  std::string label;   // "square side x error"
  std::string value;   // formatted for the page, with its unit
  std::string target;  // "|e| <= 0.5 mm"; empty: shown without a target
  bool has_target = false;
  bool passed = false;
};

// The task's headline figures from metrics.json (by task: square, lines, force step, hold).
std::vector<Headline> headline_figures(const RunData& run);

std::string summary_section(const RunData& run, const std::vector<RunPlot>& plots);

// The stills strip: first, middle and last frame of each camera in frames/.
std::string stills_strip(const std::filesystem::path& run_dir);

}  // namespace testbed::report
