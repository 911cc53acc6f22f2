#include "hal/replay/replay_log.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <system_error>

namespace testbed::hal::replay {

namespace {

constexpr std::size_t kMaxColumnNameBytes = 256;

bool name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '-';
}

// The next line of `text` from `pos` (its '\n' and a '\r' before it left out); false at the end.
bool next_line(std::string_view text, std::size_t& pos, std::string_view& line) {
  if (pos >= text.size()) return false;
  const std::size_t end = text.find('\n', pos);
  line = text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
  pos = end == std::string_view::npos ? text.size() : end + 1;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return true;
}

// A field as printed by fmt's "{}": shortest round-trip decimal, "nan", "inf". Nothing else
// (no blanks, no '+', no trailing text).
bool parse_number(std::string_view field, double& value) {
  if (field.empty()) return false;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, value);
  return ec == std::errc() && ptr == end;
}

// A field of a message, shortened: the file may hold anything, the message stays one line.
std::string shown(std::string_view field) {
  std::string out;
  for (char c : field.substr(0, 40)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  if (field.size() > 40) out += "...";
  return out;
}

}  // namespace

std::optional<std::size_t> ReplayLog::column(std::string_view name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) return i;
  }
  return std::nullopt;
}

std::string ReplayLog::where(std::size_t row, std::string_view message) const {
  return fmt::format("{}:{}: {}", source_, line_of(row), message);
}

void ReplayLog::require_finite(std::size_t column) const {
  for (std::size_t r = 0; r < rows(); ++r) {
    if (!std::isfinite(at(r, column))) {
      throw ReplayLogError(where(r, fmt::format("column {} is {}: the replay needs a number there",
                                                columns_[column], at(r, column))));
    }
  }
}

void ReplayLog::parse_header(std::string_view line) {
  const auto fail = [this](std::string_view message) {
    return ReplayLogError(fmt::format("{}:1: {}", source_, message));
  };
  if (line.empty()) throw fail("no header: a log.csv starts with its column names (t_s,...)");
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    const std::string_view name = line.substr(start, comma - start);
    if (name.empty() || name.size() > kMaxColumnNameBytes) {
      throw fail(fmt::format("column {} has {} name", columns_.size() + 1,
                             name.empty() ? "an empty" : "too long a"));
    }
    for (char c : name) {
      if (!name_char(c)) {
        throw fail(fmt::format("column name '{}' is not a log column's (letters, digits, _ . -)",
                               shown(name)));
      }
    }
    if (column(name)) throw fail(fmt::format("column {} appears twice", name));
    if (columns_.size() == kMaxColumns)
      throw fail(fmt::format("more than {} columns", kMaxColumns));
    columns_.emplace_back(name);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  const auto t = column("t_s");
  if (!t) throw fail("no t_s column: the replay needs each row's time");
  t_column_ = *t;
}

ReplayLog ReplayLog::parse(std::string_view text, std::string source) {
  ReplayLog log;
  log.source_ = std::move(source);
  const auto fail = [&log](std::size_t line, std::string_view message) {
    return ReplayLogError(fmt::format("{}:{}: {}", log.source_, line, message));
  };
  std::size_t pos = 0;
  std::string_view line;
  next_line(text, pos, line);
  log.parse_header(line);

  const std::size_t n = log.columns_.size();
  for (std::size_t line_no = 2; next_line(text, pos, line); ++line_no) {
    if (line.empty()) {
      // A final newline ends the file; an empty line inside it is a damaged file.
      if (pos >= text.size()) break;
      throw fail(line_no, "empty line");
    }
    // Every row `testbed run` writes ends with its line end: a last row without one was cut off
    // while written (a run still going, or one that crashed), and its last number may be short.
    if (pos >= text.size() && text.back() != '\n') {
      throw fail(line_no,
                 "the last row has no line end: cut off while it was written (a run "
                 "still going, or one that crashed)? remove the line");
    }
    std::size_t fields = 0;
    for (std::size_t start = 0;;) {
      const std::size_t comma = line.find(',', start);
      const std::string_view field = line.substr(start, comma - start);
      if (++fields > n) {
        throw fail(line_no, fmt::format("more fields than the header's {} columns", n));
      }
      double value = 0.0;
      if (!parse_number(field, value)) {
        throw fail(line_no, fmt::format("column {}: '{}' is not a number", log.columns_[fields - 1],
                                        shown(field)));
      }
      log.values_.push_back(value);
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (fields != n) {
      throw fail(line_no,
                 fmt::format("{} fields, the header has {} columns (a cut-off row?)", fields, n));
    }
    const std::size_t row = log.rows() - 1;
    const double t_s = log.t_s(row);
    if (!std::isfinite(t_s)) throw fail(line_no, fmt::format("t_s is {}", t_s));
    if (row > 0 && !(t_s > log.t_s(row - 1))) {
      throw fail(line_no, fmt::format("t_s = {} s does not come after the row before's {} s", t_s,
                                      log.t_s(row - 1)));
    }
  }
  if (log.rows() == 0) throw fail(2, "no rows: the recording holds no control cycle");
  return log;
}

ReplayLog ReplayLog::read(const std::filesystem::path& file) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) throw ReplayLogError(fmt::format("{}: cannot read: {}", file.string(), ec.message()));
  if (size > kMaxFileBytes) {
    throw ReplayLogError(fmt::format("{}: {} bytes, more than the replay reads ({} bytes)",
                                     file.string(), size, kMaxFileBytes));
  }
  std::ifstream in(file, std::ios::binary);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(text.size()))) {
    throw ReplayLogError(fmt::format("{}: cannot read it", file.string()));
  }
  return parse(text, file.string());
}

ReplayLog ReplayLog::read_header(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ReplayLogError(fmt::format("{}: cannot read it", file.string()));
  // At most the longest header there can be; the rest of the file is not read.
  std::string text(kMaxColumns * (kMaxColumnNameBytes + 1) + 2, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  const bool filled = static_cast<std::size_t>(in.gcount()) == text.size();
  text.resize(static_cast<std::size_t>(in.gcount()));
  ReplayLog log;
  log.source_ = file.string();
  if (filled && text.find('\n') == std::string::npos) {
    throw ReplayLogError(fmt::format("{}:1: the header is longer than any log's", log.source_));
  }
  std::size_t pos = 0;
  std::string_view line;
  next_line(text, pos, line);
  log.parse_header(line);
  return log;
}

}  // namespace testbed::hal::replay
