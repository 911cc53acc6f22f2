#pragma once
// A CSV file written row by row: a header naming every column (with units), then numbers in
// the shortest form that reads back to the same double, so logs of equal runs are equal byte
// for byte. Flushed periodically and on close, so an aborted run keeps its rows.
//
// A failed write (disk full, the folder removed, a quota) is kept as a message naming the file
// and the system's error; the file is cut back to its last whole row, so what was written stays
// readable, and nothing more is written. Written through the file descriptor, not an ofstream,
// because a stream's failbit says that a write failed but not why.
#include <filesystem>
#include <string>
#include <vector>

namespace testbed::outputs {

class CsvWriter {
 public:
  // Throws std::runtime_error naming the file and the error when it cannot be created.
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
  bool good() const { return error_.empty(); }  // false after a failed write
  // "<file>: write failed: <the system's error>" after a failed write; empty before.
  const std::string& error() const { return error_; }

 private:
  int fd_ = -1;
  std::filesystem::path file_;
  size_t columns_;
  size_t rows_ = 0;
  int flush_every_rows_;
  std::string buffer_;
  long long bytes_on_disk_ = 0;  // whole rows only
  std::string error_;
};

}  // namespace testbed::outputs
