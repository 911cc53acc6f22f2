#include "net/pty.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "net/fd_io.h"

namespace testbed::net {

Pty Pty::open() {
  Pty p;
  p.master_ = Fd(::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (!p.master_ || ::grantpt(p.master_.get()) != 0 || ::unlockpt(p.master_.get()) != 0) {
    throw NetError(fmt::format("cannot open a pseudo-terminal: {}", std::strerror(errno)));
  }
  char name[128] = {};
  if (::ptsname_r(p.master_.get(), name, sizeof name) != 0) {
    throw NetError(fmt::format("cannot name the pseudo-terminal: {}", std::strerror(errno)));
  }
  p.slave_path_ = name;
  p.slave_ = Fd(::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (!p.slave_) {
    throw NetError(fmt::format("cannot open {}: {}", name, std::strerror(errno)));
  }
  // Raw until the host sets its own mode: no echo of the host's requests back to it, no
  // newline translation of the device's bytes.
  termios tio{};
  if (::tcgetattr(p.slave_.get(), &tio) == 0) {
    ::cfmakeraw(&tio);
    ::tcsetattr(p.slave_.get(), TCSANOW, &tio);
  }
  return p;
}

IoStatus Pty::read_some(void* data, std::size_t n, std::size_t& got, Milliseconds timeout) {
  return fd_read_some(master_.get(), data, n, got, timeout);
}

IoStatus Pty::write_all(const void* data, std::size_t n, Milliseconds timeout) {
  return fd_write_all(master_.get(), data, n, timeout);
}

std::optional<int> Pty::host_baud() const {
  termios tio{};
  if (!slave_ || ::tcgetattr(slave_.get(), &tio) != 0) return std::nullopt;
  static const struct {
    speed_t code;
    int baud;
  } kSpeeds[] = {{B9600, 9600},     {B19200, 19200},     {B38400, 38400},    {B57600, 57600},
                 {B115200, 115200}, {B230400, 230400},   {B460800, 460800},  {B500000, 500000},
                 {B921600, 921600}, {B1000000, 1000000}, {B2000000, 2000000}};
  const speed_t s = ::cfgetospeed(&tio);
  for (const auto& k : kSpeeds) {
    if (k.code == s) return k.baud;
  }
  return std::nullopt;
}

void Pty::close() {
  master_.reset();
  slave_.reset();
}

}  // namespace testbed::net
