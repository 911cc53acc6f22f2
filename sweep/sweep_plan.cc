#include "sweep/sweep_plan.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>

namespace testbed::sweep {

namespace {

// SplitMix64 (Steele, Lea, Flood 2014): small, fast, and fully specified, so samples are the
// same everywhere.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // In [0, 1), 53 random bits.
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  uint64_t state_;
};

std::string sample(const RandomKey& k, SplitMix64& rng) {
  const double u = rng.unit();
  switch (k.kind) {
    case RandomKey::Kind::kUniform:
      return fmt::format("{:.6g}", k.low + (k.high - k.low) * u);
    case RandomKey::Kind::kLogUniform:
      return fmt::format("{:.6g}", k.low * std::pow(k.high / k.low, u));
    case RandomKey::Kind::kInteger: {
      const auto lo = static_cast<int64_t>(k.low), hi = static_cast<int64_t>(k.high);
      const auto span = static_cast<double>(hi - lo + 1);
      return fmt::format("{}", lo + static_cast<int64_t>(std::floor(u * span)));
    }
    case RandomKey::Kind::kChoice: {
      const auto n = static_cast<double>(k.choices.size());
      return k.choices[static_cast<size_t>(std::floor(u * n))];
    }
  }
  return {};
}

}  // namespace

std::vector<std::string> SweepRun::overrides(const SweepFile& sweep) const {
  std::vector<std::string> o = sweep.fixed;
  for (const auto& [key, value] : values) o.push_back(key + "=" + value);
  return o;
}

std::string SweepRun::label() const {
  std::string s;
  for (const auto& [key, value] : values) s += (s.empty() ? "" : " ") + key + "=" + value;
  return s;
}

std::vector<SweepRun> expand_plan(const SweepFile& sweep) {
  // The random samples first: sample s is the same for every grid point.
  std::vector<std::vector<std::pair<std::string, std::string>>> samples;
  if (sweep.random.count > 0) {
    SplitMix64 rng(sweep.random.seed);
    for (int s = 0; s < sweep.random.count; ++s) {
      std::vector<std::pair<std::string, std::string>> one;
      for (const RandomKey& k : sweep.random.keys) one.emplace_back(k.key, sample(k, rng));
      samples.push_back(std::move(one));
    }
  } else {
    samples.emplace_back();
  }
  size_t points = 1;
  for (const GridAxis& a : sweep.grid) points *= a.values.size();

  std::vector<SweepRun> runs;
  runs.reserve(points * samples.size());
  for (size_t p = 0; p < points; ++p) {
    // Mixed-radix digits of p, the last axis fastest.
    std::vector<std::pair<std::string, std::string>> point(sweep.grid.size());
    size_t rest = p;
    for (size_t a = sweep.grid.size(); a-- > 0;) {
      const GridAxis& axis = sweep.grid[a];
      point[a] = {axis.key, axis.values[rest % axis.values.size()]};
      rest /= axis.values.size();
    }
    for (const auto& s : samples) {
      SweepRun run{static_cast<int>(runs.size()), point};
      run.values.insert(run.values.end(), s.begin(), s.end());
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

}  // namespace testbed::sweep
