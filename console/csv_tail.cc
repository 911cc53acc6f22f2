#include "console/csv_tail.h"

#include <cmath>
#include <cstdlib>
#include <fstream>

namespace testbed::console {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  for (char c : line) {
    if (c == ',') {
      out.push_back(std::move(field));
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  out.push_back(std::move(field));
  return out;
}

double csv_number(const std::string& field) {
  if (field.empty()) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (end == field.c_str() || *end != '\0') return std::nan("");
  return v;
}

int CsvTail::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::vector<std::string>> CsvTail::feed(const std::string& bytes) {
  std::vector<std::vector<std::string>> rows;
  std::size_t start = 0;
  while (start < bytes.size()) {
    const std::size_t nl = bytes.find('\n', start);
    const std::size_t end = nl == std::string::npos ? bytes.size() : nl;
    if (!skipping_long_line_) partial_.append(bytes, start, end - start);
    if (partial_.size() > kMaxLineBytes) {
      partial_.clear();
      skipping_long_line_ = true;
    }
    if (nl == std::string::npos) break;
    if (skipping_long_line_) {
      skipping_long_line_ = false;
    } else if (header_.empty()) {
      header_ = split_csv_line(partial_);
    } else if (!partial_.empty()) {
      rows.push_back(split_csv_line(partial_));
    }
    partial_.clear();
    start = nl + 1;
  }
  return rows;
}

std::vector<std::vector<std::string>> CsvTail::read_rows(std::size_t max_bytes) {
  std::ifstream in(file_, std::ios::binary);
  if (!in) return {};
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  if (size < offset_) {  // the file was replaced (a new run in the same folder): start over
    offset_ = 0;
    partial_.clear();
    header_.clear();
    skipping_long_line_ = false;
  }
  if (size == offset_) return {};
  const std::uint64_t n = std::min<std::uint64_t>(size - offset_, max_bytes);
  std::string bytes(static_cast<std::size_t>(n), '\0');
  in.seekg(static_cast<std::streamoff>(offset_));
  in.read(bytes.data(), static_cast<std::streamsize>(n));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  offset_ += bytes.size();
  return feed(bytes);
}

}  // namespace testbed::console
