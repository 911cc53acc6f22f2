#pragma once
// A pseudo-terminal pair for the virtual sensor: the device side (the master) is held here, the
// host side (the slave, /dev/pts/N) is what a backend opens as its serial port. The slave is
// held open too, so the master never sees a hang-up between the backend's opens and its
// termios settings (speed, raw mode) can be read back. Closing the pair is "unplugging" it.
#include <optional>
#include <string>

#include "net/tcp.h"

namespace testbed::net {

class Pty {
 public:
  // Throws NetError when no pseudo-terminal can be had.
  static Pty open();
  const std::string& slave_path() const { return slave_path_; }
  IoStatus read_some(void* data, std::size_t n, std::size_t& got, Milliseconds timeout);
  IoStatus write_all(const void* data, std::size_t n, Milliseconds timeout);
  // The baud rate the host side set (a pty carries no real speed; the device compares it with
  // its own to behave as a UART at the wrong speed does). nullopt: not a standard speed.
  std::optional<int> host_baud() const;
  // Unplug: both ends closed; the host's reads see a hang-up.
  void close();
  bool is_open() const { return static_cast<bool>(master_); }

 private:
  Fd master_;
  Fd slave_;
  std::string slave_path_;
};

}  // namespace testbed::net
