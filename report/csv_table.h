#pragma once
// A numeric CSV table read whole into memory, columns looked up by header name.
//
// Hand-written rather than a Debian library: the only packaged C++ parser (libfccp-dev, a 2016
// snapshot) fixes the column count at compile time, while our logs gain columns over time
// (pos_error_mm, rot_error_deg) and readers must cope with any set. The files are written by
// outputs::CsvWriter (plain comma-separated numbers, no quoting), so a simple reader suffices;
// quoted fields are still unquoted so a hand-edited file does not misalign columns.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace testbed::report {

class CsvTable {
 public:
  // Reads `file`; throws std::runtime_error naming the file if it cannot be opened or has no
  // header. Cells that are not numbers (or are missing at the end of a short row) read as NaN,
  // so one bad cell does not lose a whole run's plot.
  static CsvTable read(const std::filesystem::path& file);

  const std::vector<std::string>& columns() const { return names_; }
  size_t rows() const { return rows_; }
  bool has(const std::string& column) const { return index_.count(column) != 0; }

  // The column's values; throws std::out_of_range naming the column if it is absent.
  const std::vector<double>& column(const std::string& name) const;
  // The column's values, or nullptr if absent (for optional columns).
  const std::vector<double>* find(const std::string& name) const;

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, size_t> index_;
  std::vector<std::vector<double>> data_;  // data_[column][row]
  size_t rows_ = 0;
  std::filesystem::path file_;
};

}  // namespace testbed::report
