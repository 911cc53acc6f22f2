#pragma once
// A console reporter that also prints, after the run, each benchmark's time as a ratio against a
// baseline benchmark measured in the same run (speed targets are ratios, not absolute times).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "bench/summary_json.h"

namespace testbed::bench {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  // pairs: {benchmark name, baseline benchmark name}, compared per iteration, times a factor
  // (e.g. the number of physics steps in one control cycle).
  struct Pair {
    std::string name, baseline;
    double baseline_factor = 1.0;
    std::string what;
  };
  explicit RatioReporter(std::vector<Pair> pairs)
      : ConsoleReporter(OO_Tabular), pairs_(std::move(pairs)) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Iteration) times_ns_[r.benchmark_name()] = r.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nRatios (same run):\n");
    for (const Pair& p : pairs_) {
      const auto a = times_ns_.find(p.name), b = times_ns_.find(p.baseline);
      if (a == times_ns_.end() || b == times_ns_.end()) continue;
      const double ratio = a->second / (b->second * p.baseline_factor);
      std::printf("  %-45s %8.3f  (%s)\n", p.name.c_str(), ratio, p.what.c_str());
      figures_[p.name + " / " + p.baseline + "_ratio"] = ratio;
    }
    write_summary_json(figures_);
  }

 private:
  std::vector<Pair> pairs_;
  std::map<std::string, double> times_ns_;
  std::map<std::string, double> figures_;  // the ratios, for summary.json
};

}  // namespace testbed::bench
