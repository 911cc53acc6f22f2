#include "net/fd_io.h"

#include <poll.h>
#include <unistd.h>

#include <cerrno>

#include "net/posix_io.h"

namespace testbed::net {

using SteadyClock = std::chrono::steady_clock;

IoStatus fd_read_some(int fd, void* data, std::size_t n, std::size_t& got, Milliseconds timeout) {
  got = 0;
  if (fd < 0) return IoStatus::closed;
  const auto deadline = SteadyClock::now() + timeout;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const ssize_t r = ::read(fd, data, n);
    if (r > 0) {
      got = static_cast<std::size_t>(r);
      return IoStatus::ok;
    }
    if (r == 0) return IoStatus::closed;
    if (errno == EINTR) continue;
    // EIO: a terminal whose other end hung up (a pty master closed, a USB adapter pulled).
    if (errno == EIO || errno == ENXIO || errno == ENODEV) return IoStatus::closed;
    if (errno != EAGAIN && errno != EWOULDBLOCK) return IoStatus::error;
    if (const IoStatus w = wait_ready(fd, POLLIN, deadline, HangUp::terminal); w != IoStatus::ok)
      return w;
  }
  return IoStatus::error;
}

IoStatus fd_write_all(int fd, const void* data, std::size_t n, Milliseconds timeout) {
  if (fd < 0) return IoStatus::closed;
  const auto* bytes = static_cast<const unsigned char*>(data);
  const auto deadline = SteadyClock::now() + timeout;
  std::size_t done = 0;
  for (int attempt = 0; done < n && attempt < 100000; ++attempt) {
    const ssize_t r = ::write(fd, bytes + done, n - done);
    if (r > 0) {
      done += static_cast<std::size_t>(r);
      continue;
    }
    if (r < 0 && errno == EINTR) continue;
    if (r < 0 && (errno == EIO || errno == ENXIO || errno == ENODEV || errno == EPIPE)) {
      return IoStatus::closed;
    }
    if (r < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return IoStatus::error;
    if (const IoStatus w = wait_ready(fd, POLLOUT, deadline, HangUp::terminal); w != IoStatus::ok)
      return w;
  }
  return done == n ? IoStatus::ok : IoStatus::error;
}

}  // namespace testbed::net
