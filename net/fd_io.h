#pragma once
// Bounded reads and writes on a non-blocking descriptor that is not a socket (a serial port, a
// pseudo-terminal): every wait is a poll() with a deadline, so a silent peer is a timeout after
// a known time, never a hang.
#include <chrono>
#include <cstddef>

#include "net/tcp.h"

namespace testbed::net {

// Whatever is there (at least one byte), up to n. A hung-up line (the device unplugged, the pty's
// other end closed) is `closed`.
IoStatus fd_read_some(int fd, void* data, std::size_t n, std::size_t& got, Milliseconds timeout);
IoStatus fd_write_all(int fd, const void* data, std::size_t n, Milliseconds timeout);

}  // namespace testbed::net
