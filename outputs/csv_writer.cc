#include "outputs/csv_writer.h"

#include <fmt/format.h>

#include <stdexcept>

namespace testbed::outputs {

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<std::string> columns,
                     int flush_every_rows)
    : out_(file, std::ios::binary | std::ios::trunc),
      file_(file),
      columns_(columns.size()),
      flush_every_rows_(flush_every_rows) {
  if (!out_) throw std::runtime_error(fmt::format("{}: cannot write", file.string()));
  for (size_t i = 0; i < columns.size(); ++i) {
    buffer_ += (i ? "," : "") + columns[i];
  }
  buffer_ += '\n';
  flush();
}

CsvWriter::~CsvWriter() { flush(); }

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_) {
    throw std::logic_error(fmt::format("{}: row has {} values for {} columns", file_.string(),
                                       values.size(), columns_));
  }
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) buffer_ += ',';
    fmt::format_to(std::back_inserter(buffer_), "{}", values[i]);
  }
  buffer_ += '\n';
  if (++rows_ % static_cast<size_t>(flush_every_rows_) == 0) flush();
}

void CsvWriter::flush() {
  out_ << buffer_;
  out_.flush();
  buffer_.clear();
}

}  // namespace testbed::outputs
