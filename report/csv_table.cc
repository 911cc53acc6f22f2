#include "report/csv_table.h"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "outputs/csv_line.h"

namespace testbed::report {
namespace {

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

double parse_number(const std::string& cell) {
  const std::string s = trim(cell);
  double value = std::numeric_limits<double>::quiet_NaN();
  if (s.empty()) return value;
  // from_chars is locale-independent (strtod is not) and accepts the "nan"/"inf" that fmt
  // writes for non-finite values.
  const char* begin = s.data() + (s[0] == '+' ? 1 : 0);
  const auto [end, ec] = std::from_chars(begin, s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return value;
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", file.string()));
  CsvTable table;
  table.file_ = file;
  std::string line;
  if (!std::getline(in, line) || trim(line).empty()) {
    throw std::runtime_error(fmt::format("{}: no header row", file.string()));
  }
  for (const std::string& cell : outputs::split_csv_line(line)) {
    const std::string name = trim(cell);
    // A duplicated name keeps its first column, so lookups stay unambiguous.
    table.index_.emplace(name, table.names_.size());
    table.names_.push_back(name);
  }
  table.data_.resize(table.names_.size());
  while (std::getline(in, line)) {
    if (trim(line).empty()) continue;
    const std::vector<std::string> cells = outputs::split_csv_line(line);
    for (size_t c = 0; c < table.names_.size(); ++c) {
      table.data_[c].push_back(c < cells.size() ? parse_number(cells[c])
                                                : std::numeric_limits<double>::quiet_NaN());
    }
    ++table.rows_;
  }
  return table;
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  const std::vector<double>* values = find(name);
  if (!values) {
    throw std::out_of_range(fmt::format("{}: no column '{}'", file_.string(), name));
  }
  return *values;
}

const std::vector<double>* CsvTable::find(const std::string& name) const {
  const auto it = index_.find(name);
  return it == index_.end() ? nullptr : &data_[it->second];
}

}  // namespace testbed::report
