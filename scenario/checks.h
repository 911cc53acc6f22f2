#pragma once
// Value checks used by the schema. A check returns an empty string when the value is fine,
// else a sentence saying what is wrong. Each also says what it allows (Limits), so the same
// visit() lists give the reader's checks and the JSON Schema (`testbed schema`).
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace testbed::scenario::checks {

struct Limits {
  std::optional<double> minimum, maximum;  // inclusive
  std::optional<double> exclusive_minimum;
  std::vector<std::string> choices;  // one_of
  std::optional<size_t> items;       // exact list length
};

template <class T>
class Check {
 public:
  Check() = default;
  Check(std::function<std::string(const T&)> fn, Limits limits)
      : fn_(std::move(fn)), limits_(std::move(limits)) {}
  explicit operator bool() const { return static_cast<bool>(fn_); }
  std::string operator()(const T& v) const { return fn_(v); }
  const Limits& limits() const { return limits_; }

 private:
  std::function<std::string(const T&)> fn_;
  Limits limits_;
};

inline Check<double> positive() {
  return {[](const double& v) { return v > 0 ? "" : fmt::format("must be > 0, got {}", v); },
          {std::nullopt, std::nullopt, 0.0, {}, std::nullopt}};
}
inline Check<double> non_negative() {
  return {[](const double& v) { return v >= 0 ? "" : fmt::format("must be >= 0, got {}", v); },
          {0.0, std::nullopt, std::nullopt, {}, std::nullopt}};
}
inline Check<double> in_range(double lo, double hi) {
  return {[=](const double& v) {
            return (v >= lo && v <= hi) ? ""
                                        : fmt::format("must be in [{}, {}], got {}", lo, hi, v);
          },
          {lo, hi, std::nullopt, {}, std::nullopt}};
}
inline Check<int> at_least(int lo) {
  return {[=](const int& v) { return v >= lo ? "" : fmt::format("must be >= {}, got {}", lo, v); },
          {static_cast<double>(lo), std::nullopt, std::nullopt, {}, std::nullopt}};
}
inline Check<int> int_in_range(int lo, int hi) {
  return {[lo, hi](const int& v) {
            return v >= lo && v <= hi ? std::string()
                                      : fmt::format("must be in [{}, {}], got {}", lo, hi, v);
          },
          {static_cast<double>(lo), static_cast<double>(hi), std::nullopt, {}, std::nullopt}};
}
inline Check<std::string> one_of(std::vector<std::string> choices) {
  Limits limits;
  limits.choices = choices;
  return {[c = std::move(choices)](const std::string& v) {
            for (const auto& x : c) {
              if (x == v) return std::string();
            }
            return fmt::format("'{}' is not one of: {}", v, fmt::join(c, ", "));
          },
          std::move(limits)};
}
inline Check<std::vector<double>> size_is(size_t n) {
  return {[=](const std::vector<double>& v) {
            return v.size() == n ? "" : fmt::format("needs {} numbers, got {}", n, v.size());
          },
          {std::nullopt, std::nullopt, std::nullopt, {}, n}};
}
inline Check<std::vector<double>> all_positive(size_t n) {
  return {[=](const std::vector<double>& v) {
            if (v.size() != n) return fmt::format("needs {} numbers, got {}", n, v.size());
            for (double x : v) {
              if (!(x > 0)) return fmt::format("every value must be > 0, got {}", x);
            }
            return std::string();
          },
          {std::nullopt, std::nullopt, 0.0, {}, n}};
}

}  // namespace testbed::scenario::checks
