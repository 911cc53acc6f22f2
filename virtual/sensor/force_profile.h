#pragma once
// What the virtual sensor serves: a constant, or a force profile from a CSV (time_s, force_N),
// e.g. the plate force column of a sim run's log.csv, held from each sample to the next (so the
// served values are exactly the file's) and held at its last value after its end.
#include <string>
#include <utility>
#include <vector>

namespace testbed::virtual_sensor {

class ForceProfile {
 public:
  static ForceProfile constant(double force_N);
  // FILE.csv with a header line; `column`: a column's name or 0-based index (empty: column 1).
  // Time is the first column. Throws std::runtime_error naming the file, line and value.
  static ForceProfile from_csv(const std::string& path, const std::string& column);
  double at(double t_s) const;
  const std::vector<std::pair<double, double>>& samples() const { return samples_; }

 private:
  std::vector<std::pair<double, double>> samples_;  // (t_s, force_N), t ascending
};

}  // namespace testbed::virtual_sensor
