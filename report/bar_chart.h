#pragma once
// Side-by-side bars comparing runs: one panel per metric (each with its own y axis, since
// millimetres and newtons share no scale), one coloured bar per run, a shared legend.
#include <filesystem>
#include <string>
#include <vector>

namespace testbed::report {

struct BarChart {
  std::string title;
  std::vector<std::string> groups;          // legend entries, one per bar within a panel (the runs)
  std::vector<std::string> metrics;         // one panel each
  std::vector<std::vector<double>> values;  // values[metric][group]; NaN = missing, drawn "-"
  int width = 1200;
  int height = 0;  // 0: derived from the panel rows
};

// Writes `<stem>.png` / `<stem>.svg` as the drivers allow; returns the files written. Throws
// std::invalid_argument if there is no metric or no group, or the value grid has the wrong
// shape.
std::vector<std::filesystem::path> write_bar_chart(const BarChart& chart,
                                                   const std::filesystem::path& stem);

}  // namespace testbed::report
