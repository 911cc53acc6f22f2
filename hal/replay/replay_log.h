#pragma once
// A recorded run's log.csv (tasks' log rows, written by outputs::AsyncCsvWriter): a header of
// column names, then one row of numbers per logged control cycle. The file comes from disk,
// maybe from another machine, so nothing in it is trusted: the header's names are checked (no
// empty or repeated name, a `t_s` column), every row must have the header's field count and
// only numbers ("nan" allowed: a logged value that was not there), `t_s` finite and strictly
// increasing, and every error names the file and its line. Nothing is sized from the file's
// own claims: the table grows row by row, the file's size is capped.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace testbed::hal::replay {

// "file:line: what is wrong" (line 1 is the header).
class ReplayLogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ReplayLog {
 public:
  // Parses `text`; `source` names it in errors (the file's path).
  static ReplayLog parse(std::string_view text, std::string source);
  // Reads and parses a file (at most kMaxFileBytes).
  static ReplayLog read(const std::filesystem::path& file);
  // The header alone (no rows): which columns a file has, without reading all of it.
  static ReplayLog read_header(const std::filesystem::path& file);
  static constexpr std::size_t kMaxFileBytes = std::size_t{1} << 30;
  static constexpr std::size_t kMaxColumns = 4096;

  const std::string& source() const { return source_; }
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
  std::optional<std::size_t> column(std::string_view name) const;
  double at(std::size_t row, std::size_t column) const {
    return values_[row * columns_.size() + column];
  }
  double t_s(std::size_t row) const { return at(row, t_column_); }
  // The file's line of a row (the header is line 1), for messages.
  static std::size_t line_of(std::size_t row) { return row + 2; }
  // "file:line: message", as every error of the recording reads.
  std::string where(std::size_t row, std::string_view message) const;
  // A column the replay reads must hold a number in every row: the first NaN or infinity is
  // an error naming its line.
  void require_finite(std::size_t column) const;

 private:
  // Parses the header line into columns_ and t_column_.
  void parse_header(std::string_view line);

  std::string source_;
  std::vector<std::string> columns_;
  std::vector<double> values_;  // row major
  std::size_t t_column_ = 0;
};

}  // namespace testbed::hal::replay
