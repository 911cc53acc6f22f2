#pragma once
// A CSV file written row by row: a header naming every column (with units), then numbers in
// the shortest form that reads back to the same double, so logs of equal runs are equal byte
// for byte. Flushed periodically and on close, so an aborted run keeps its rows.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace testbed::outputs {

class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& file, std::vector<std::string> columns,
            int flush_every_rows = 100);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // One row, exactly as many values as columns.
  void row(const std::vector<double>& values);
  void flush();
  size_t columns() const { return columns_; }
  size_t rows() const { return rows_; }
  bool good() const { return static_cast<bool>(out_); }  // false after a failed write

 private:
  std::ofstream out_;
  std::filesystem::path file_;
  size_t columns_;
  size_t rows_ = 0;
  int flush_every_rows_;
  std::string buffer_;
};

}  // namespace testbed::outputs
