#include "outputs/csv_writer.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace testbed::outputs {

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<std::string> columns,
                     int flush_every_rows)
    : file_(file), columns_(columns.size()), flush_every_rows_(flush_every_rows) {
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    throw std::runtime_error(
        fmt::format("{}: cannot write: {}", file.string(), std::strerror(errno)));
  }
  for (size_t i = 0; i < columns.size(); ++i) {
    buffer_ += (i ? "," : "") + columns[i];
  }
  buffer_ += '\n';
  flush();
  if (!good()) {
    ::close(fd_);
    throw std::runtime_error(error_);
  }
}

CsvWriter::~CsvWriter() {
  flush();
  if (fd_ >= 0) ::close(fd_);
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_) {
    throw std::logic_error(fmt::format("{}: row has {} values for {} columns", file_.string(),
                                       values.size(), columns_));
  }
  if (!good()) return;  // the file ends at its last whole row
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) buffer_ += ',';
    fmt::format_to(std::back_inserter(buffer_), "{}", values[i]);
  }
  buffer_ += '\n';
  if (++rows_ % static_cast<size_t>(flush_every_rows_) == 0) flush();
}

void CsvWriter::flush() {
  if (!good() || buffer_.empty()) {
    buffer_.clear();
    return;
  }
  size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    const int err = n < 0 ? errno : ENOSPC;  // a write of 0 bytes: no room
    error_ = fmt::format("{}: write failed: {}", file_.string(), std::strerror(err));
    // Back to the last whole row written, so a reader never meets half a row.
    const size_t last_newline = buffer_.rfind('\n', done == 0 ? 0 : done - 1);
    const size_t whole = (done == 0 || last_newline == std::string::npos) ? 0 : last_newline + 1;
    if (::ftruncate(fd_, bytes_on_disk_ + static_cast<long long>(whole)) == 0) {
      bytes_on_disk_ += static_cast<long long>(whole);
    }
    buffer_.clear();
    return;
  }
  bytes_on_disk_ += static_cast<long long>(done);
  buffer_.clear();
}

}  // namespace testbed::outputs
