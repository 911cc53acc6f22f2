#include "analysis/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace testbed::analysis {

double mean(std::span<const double> samples) {
  double sum = 0.0;
  for (const double x : samples) sum += x;
  return samples.empty() ? 0.0 : sum / static_cast<double>(samples.size());
}

Summary summary_of(std::span<const double> samples) {
  Summary s;
  s.n = static_cast<long>(samples.size());
  if (samples.empty()) return s;
  for (const double x : samples) {
    s.mean += x;
    s.mean_abs += std::abs(x);
    s.max_abs = std::max(s.max_abs, std::abs(x));
  }
  s.mean /= static_cast<double>(samples.size());
  s.mean_abs /= static_cast<double>(samples.size());
  for (const double x : samples) s.stddev += (x - s.mean) * (x - s.mean);
  s.stddev = std::sqrt(s.stddev / static_cast<double>(samples.size()));
  return s;
}

double percentile(std::vector<double> samples, double p) {
  if (samples.empty()) return 0.0;
  const auto k = static_cast<std::ptrdiff_t>(p * static_cast<double>(samples.size() - 1) + 0.5);
  std::nth_element(samples.begin(), samples.begin() + k, samples.end());
  return samples[static_cast<std::size_t>(k)];
}

}  // namespace testbed::analysis
