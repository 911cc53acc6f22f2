#include "virtual/sensor/force_profile.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "outputs/csv_line.h"

namespace testbed::virtual_sensor {

namespace {

bool parse_double(const std::string& s, double& v) {
  try {
    std::size_t used = 0;
    v = std::stod(s, &used);
    return used == s.size() || (used + 1 == s.size() && s.back() == '\r');
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

ForceProfile ForceProfile::constant(double force_N) {
  ForceProfile p;
  p.samples_ = {{0.0, force_N}};
  return p;
}

ForceProfile ForceProfile::from_csv(const std::string& path, const std::string& column) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", path));
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(fmt::format("{}: empty", path));
  const std::vector<std::string> header = outputs::split_csv_line(line);
  std::size_t index = 1;
  if (!column.empty()) {
    const auto named = std::find(header.begin(), header.end(), column);
    double as_number = 0.0;
    if (named != header.end()) {
      index = static_cast<std::size_t>(named - header.begin());
    } else if (parse_double(column, as_number) && as_number >= 0 &&
               as_number == std::floor(as_number)) {
      index = static_cast<std::size_t>(as_number);
    } else {
      throw std::runtime_error(fmt::format("{}: no column '{}'", path, column));
    }
  }
  if (index >= header.size() || index == 0) {
    throw std::runtime_error(fmt::format("{}: column {} is not a force column (the file has {})",
                                         path, index, header.size()));
  }
  ForceProfile p;
  for (int n = 2; std::getline(in, line) && n < 100000000; ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = outputs::split_csv_line(line);
    double t = 0.0, f = 0.0;
    if (cells.size() <= index || !parse_double(cells[0], t) || !parse_double(cells[index], f)) {
      throw std::runtime_error(fmt::format("{}:{}: not a time and a force: '{}'", path, n, line));
    }
    if (!std::isfinite(f)) continue;  // a log's NaN (no such sensor in that phase)
    if (!p.samples_.empty() && t < p.samples_.back().first) {
      throw std::runtime_error(fmt::format("{}:{}: time goes back ({} s)", path, n, t));
    }
    p.samples_.emplace_back(t, f);
  }
  if (p.samples_.empty()) throw std::runtime_error(fmt::format("{}: no samples", path));
  return p;
}

double ForceProfile::at(double t_s) const {
  // The last sample at or before t (the first before the profile starts).
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), t_s,
                                   [](double t, const auto& s) { return t < s.first; });
  return it == samples_.begin() ? samples_.front().second : std::prev(it)->second;
}

}  // namespace testbed::virtual_sensor
