#include "net/serial_port.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "net/fd_io.h"

namespace testbed::net {

namespace {

std::optional<speed_t> speed_constant(int baud) {
  switch (baud) {
    case 1200:
      return B1200;
    case 2400:
      return B2400;
    case 4800:
      return B4800;
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 2000000:
      return B2000000;
    case 3000000:
      return B3000000;
    case 4000000:
      return B4000000;
    default:
      return std::nullopt;
  }
}

}  // namespace

bool is_standard_baud(int baud) { return speed_constant(baud).has_value(); }

SerialPort SerialPort::open(const std::string& path, int baud) {
  const std::optional<speed_t> speed = speed_constant(baud);
  if (!speed) {
    throw SerialError(SerialError::Kind::bad_speed,
                      fmt::format("{}: {} baud is not a standard speed", path, baud));
  }
  // O_NOCTTY: the port must not become this process's controlling terminal (a modem hang-up
  // would then signal us); O_NONBLOCK: every wait is our poll() with a deadline.
  Fd fd(::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (!fd) {
    const int e = errno;
    if (e == ENOENT || e == ENODEV || e == ENXIO) {
      throw SerialError(SerialError::Kind::no_such_port, fmt::format("{}: no such port", path));
    }
    if (e == EBUSY) {
      throw SerialError(SerialError::Kind::busy,
                        fmt::format("{}: busy (another program has it open)", path));
    }
    if (e == EACCES) {
      throw SerialError(
          SerialError::Kind::permission,
          fmt::format("{}: permission denied (add the user to the dialout group)", path));
    }
    throw SerialError(SerialError::Kind::other, fmt::format("{}: {}", path, std::strerror(e)));
  }
  if (::flock(fd.get(), LOCK_EX | LOCK_NB) != 0) {
    throw SerialError(SerialError::Kind::busy,
                      fmt::format("{}: busy (another program has it open)", path));
  }
  termios tio{};
  if (::tcgetattr(fd.get(), &tio) != 0) {
    throw SerialError(SerialError::Kind::other,
                      fmt::format("{}: not a serial port ({})", path, std::strerror(errno)));
  }
  ::cfmakeraw(&tio);  // 8 data bits, no parity, no echo, no line editing or translation
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);  // one stop bit, no flow control
  tio.c_cflag |= CLOCAL | CREAD;
  // VMIN 1: with O_NONBLOCK an empty port reads EAGAIN and a read of 0 bytes means hang-up
  // (VMIN 0 would make "no data yet" and "unplugged" look the same).
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, *speed);
  ::cfsetospeed(&tio, *speed);
  if (::tcsetattr(fd.get(), TCSANOW, &tio) != 0) {
    throw SerialError(SerialError::Kind::other, fmt::format("{}: cannot set {} baud 8N1: {}", path,
                                                            baud, std::strerror(errno)));
  }
  ::ioctl(fd.get(), TIOCEXCL);
  SerialPort port;
  port.fd_ = std::move(fd);
  port.path_ = path;
  port.baud_ = baud;
  port.flush();
  return port;
}

IoStatus SerialPort::read_some(void* data, std::size_t n, std::size_t& got, Milliseconds timeout) {
  return fd_read_some(fd_.get(), data, n, got, timeout);
}

IoStatus SerialPort::write_all(const void* data, std::size_t n, Milliseconds timeout) {
  return fd_write_all(fd_.get(), data, n, timeout);
}

void SerialPort::flush() {
  if (fd_) ::tcflush(fd_.get(), TCIOFLUSH);
}

}  // namespace testbed::net
