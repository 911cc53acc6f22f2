#pragma once
// A serial port (a USB CDC-ACM Arduino, an FTDI adapter, or a pseudo-terminal standing in for
// one), raw 8N1 at a standard speed, with bounded reads and writes.
//
// termios rather than libserialport: the backend needs open, raw 8N1, a speed, a flush and
// reads with a deadline on Linux, which is about a hundred lines of termios plus poll();
// libserialport's value is portability (Windows, macOS) and port enumeration, which this
// project does not need, and its blocking reads would still need the same poll loop for
// deadlines. Exclusive access: TIOCEXCL refuses other opens of the tty (root bypasses it), and
// an flock on the device refuses other processes that take the lock too (the sensor, other
// testbed runs, screen/minicom with locking), so a busy port is reported as busy.
#include <optional>
#include <stdexcept>
#include <string>

#include "net/tcp.h"

namespace testbed::net {

class SerialError : public std::runtime_error {
 public:
  enum class Kind { no_such_port, busy, permission, bad_speed, other };
  SerialError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// True for the speeds termios names (50 .. 4000000 baud: 9600, 115200, 1000000, ...).
bool is_standard_baud(int baud);

class SerialPort {
 public:
  SerialPort() = default;
  // Opens `path` raw 8N1 at `baud`, takes it exclusively and drops what was queued. Throws
  // SerialError: "no such port", "busy (another program has it open)", ...
  static SerialPort open(const std::string& path, int baud);

  IoStatus read_some(void* data, std::size_t n, std::size_t& got, Milliseconds timeout);
  IoStatus write_all(const void* data, std::size_t n, Milliseconds timeout);
  // Drops bytes received and not read, and bytes written and not sent.
  void flush();
  void close() { fd_.reset(); }
  bool is_open() const { return static_cast<bool>(fd_); }
  const std::string& path() const { return path_; }
  int baud() const { return baud_; }

 private:
  Fd fd_;
  std::string path_;
  int baud_ = 0;
};

}  // namespace testbed::net
