#pragma once
// The summary statistics the metrics, the loop's timing figures, the sweeps' charts and the
// benchmarks take of a sample, written once so that two figures of the same name are the same
// computation. Plain loops in sample order, so a figure is the same to the last bit wherever it
// is taken.
#include <span>
#include <vector>

namespace testbed::analysis {

// The arithmetic mean; 0 for no samples.
double mean(std::span<const double> samples);

// A sample's spread about its mean and about zero (an error signal's), in one pass each.
struct Summary {
  double mean = 0.0;
  double stddev = 0.0;  // the population's (divided by n)
  double max_abs = 0.0;
  double mean_abs = 0.0;
  long n = 0;
};
// All zero for no samples.
Summary summary_of(std::span<const double> samples);

// The sample at rank round(p (n - 1)) of the sorted samples (p in [0, 1]; p = 0.5 the median,
// 0.99 the 99th percentile), no interpolation; 0 for no samples.
double percentile(std::vector<double> samples, double p);

}  // namespace testbed::analysis
