#pragma once
// Reads a CSV file that another process is still writing (a run's log.csv, captures.csv,
// ink.csv): each call returns the complete rows added since the last call; a row still being
// written waits for its newline. The first line is the header. Bounded: at most max_bytes are
// read per call, and a line longer than kMaxLineBytes is skipped (not a row we write).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace testbed::console {

class CsvTail {
 public:
  static constexpr std::size_t kMaxLineBytes = 64 * 1024;
  explicit CsvTail(std::filesystem::path file) : file_(std::move(file)) {}
  // New complete rows (split on commas, no quoting: our CSVs have none).
  std::vector<std::vector<std::string>> read_rows(std::size_t max_bytes = 4 << 20);
  const std::vector<std::string>& header() const { return header_; }
  // Index of a header column, or -1.
  int column(const std::string& name) const;
  // Feeds bytes as if read from the file (the parser alone: tests and the fuzzer).
  std::vector<std::vector<std::string>> feed(const std::string& bytes);

 private:
  std::filesystem::path file_;
  std::uint64_t offset_ = 0;
  std::string partial_;
  bool skipping_long_line_ = false;
  std::vector<std::string> header_;
};

std::vector<std::string> split_csv_line(const std::string& line);
// The number in a CSV field; NaN for "nan", empty or anything else.
double csv_number(const std::string& field);

}  // namespace testbed::console
