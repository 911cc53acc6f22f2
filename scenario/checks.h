#pragma once
// Value checks used by the schema. A check returns an empty string when the value is fine,
// else a sentence saying what is wrong.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace testbed::scenario::checks {

template <class T>
using Check = std::function<std::string(const T&)>;

inline Check<double> positive() {
  return [](const double& v) { return v > 0 ? "" : fmt::format("must be > 0, got {}", v); };
}
inline Check<double> non_negative() {
  return [](const double& v) { return v >= 0 ? "" : fmt::format("must be >= 0, got {}", v); };
}
inline Check<double> in_range(double lo, double hi) {
  return [=](const double& v) {
    return (v >= lo && v <= hi) ? "" : fmt::format("must be in [{}, {}], got {}", lo, hi, v);
  };
}
inline Check<int> at_least(int lo) {
  return [=](const int& v) { return v >= lo ? "" : fmt::format("must be >= {}, got {}", lo, v); };
}
inline Check<int> int_in_range(int lo, int hi) {
  return [lo, hi](const int& v) {
    return v >= lo && v <= hi ? std::string()
                              : fmt::format("must be in [{}, {}], got {}", lo, hi, v);
  };
}
inline Check<std::string> one_of(std::vector<std::string> choices) {
  return [c = std::move(choices)](const std::string& v) {
    for (const auto& x : c) {
      if (x == v) return std::string();
    }
    return fmt::format("'{}' is not one of: {}", v, fmt::join(c, ", "));
  };
}
inline Check<std::vector<double>> size_is(size_t n) {
  return [=](const std::vector<double>& v) {
    return v.size() == n ? "" : fmt::format("needs {} numbers, got {}", n, v.size());
  };
}
inline Check<std::vector<double>> all_positive(size_t n) {
  return [=](const std::vector<double>& v) {
    if (v.size() != n) return fmt::format("needs {} numbers, got {}", n, v.size());
    for (double x : v) {
      if (!(x > 0)) return fmt::format("every value must be > 0, got {}", x);
    }
    return std::string();
  };
}

}  // namespace testbed::scenario::checks
