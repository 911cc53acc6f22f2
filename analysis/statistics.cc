#include "analysis/statistics.h"

#include <algorithm>
#include <cstddef>

namespace testbed::analysis {

double mean(std::span<const double> samples) {
  double sum = 0.0;
  for (const double x : samples) sum += x;
  return samples.empty() ? 0.0 : sum / static_cast<double>(samples.size());
}

double percentile(std::vector<double> samples, double p) {
  if (samples.empty()) return 0.0;
  const auto k = static_cast<std::ptrdiff_t>(p * static_cast<double>(samples.size() - 1) + 0.5);
  std::nth_element(samples.begin(), samples.begin() + k, samples.end());
  return samples[static_cast<std::size_t>(k)];
}

}  // namespace testbed::analysis
