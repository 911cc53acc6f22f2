#include "outputs/reserved_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace testbed::outputs {
namespace {

// Writes all of `text` at `offset`; "" or the system's error.
std::string write_all_at(int fd, const std::string& text, off_t offset) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n =
        ::pwrite(fd, text.data() + done, text.size() - done, offset + static_cast<off_t>(done));
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      return std::strerror(n < 0 ? errno : ENOSPC);
    }
  }
  return {};
}

std::string padded(const std::string& text, std::size_t size) {
  std::string out = text;
  if (out.size() < size) out.append(size - out.size(), ' ');
  return out;
}

}  // namespace

std::string write_file_atomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path temporary = file.string() + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return fmt::format("{}: write failed: {}", file.string(), std::strerror(errno));
  std::string error = write_all_at(fd, text, 0);
  // The data on the disk before the rename: after a power cut the file is the old text or the
  // new one, never a new name with no blocks behind it.
  if (error.empty() && ::fdatasync(fd) != 0) error = std::strerror(errno);
  if (::close(fd) != 0 && error.empty()) error = std::strerror(errno);
  if (error.empty() && ::rename(temporary.c_str(), file.c_str()) != 0) error = std::strerror(errno);
  if (error.empty()) return {};
  ::unlink(temporary.c_str());  // its blocks back to a disk that may be full
  return fmt::format("{}: write failed: {}", file.string(), error);
}

ReservedFile::ReservedFile(std::filesystem::path file, const std::string& first_text,
                           std::size_t reserve_bytes)
    : file_(std::move(file)), reserved_bytes_(std::max(reserve_bytes, first_text.size())) {
  if (std::string error = write_file_atomically(file_, padded(first_text, reserved_bytes_));
      !error.empty()) {
    throw std::runtime_error(error);
  }
}

std::string ReservedFile::replace(const std::string& text, const std::string& fallback) {
  const std::string error = write_file_atomically(file_, text);
  if (error.empty()) return {};
  // No room for a copy: the reserved bytes, in place.
  const std::string& kept = text.size() <= reserved_bytes_ ? text : fallback;
  if (kept.size() > reserved_bytes_) return error;
  const int fd = ::open(file_.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return error;
  // The one write that is not atomic (a reader during it may see part of each text), taken only
  // when the disk had no room for the copy.
  const std::string in_place = write_all_at(fd, padded(kept, reserved_bytes_), 0);
  ::close(fd);
  return in_place.empty() ? error + " (kept in the space reserved at the start)"
                          : error + "; in place: " + in_place;
}

}  // namespace testbed::outputs
