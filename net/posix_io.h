#pragma once
// What the transports of this folder (tcp.cc, udp.cc, fd_io.cc) share on top of POSIX: poll()
// until a deadline, what a descriptor's poll events mean, errno in words, and an IPv4 address
// from a host name. Internal to net/: the other layers see TcpStream, UdpSocket, SerialPort.
#include <netinet/in.h>
#include <poll.h>

#include <chrono>
#include <cstdint>
#include <string>

#include "net/tcp.h"

namespace testbed::net {

// poll() on `fds` until `deadline`: > 0 ready, 0 timed out, < 0 an error (errno says which).
// A signal (EINTR) restarts the wait with the time left.
int poll_until(pollfd* fds, nfds_t count, std::chrono::steady_clock::time_point deadline);

// What a hang-up or an error event means on the descriptor:
//   socket:   POLLERR is an error; POLLHUP with data left still reads (the read says closed)
//   terminal: POLLHUP or POLLERR without the events asked for is the line gone: closed (a
//             serial adapter unplugged, a pty whose other end closed)
enum class HangUp { socket, terminal };

// Waits until `fd` is ready for `events` (POLLIN, POLLOUT) or the deadline passes.
IoStatus wait_ready(int fd, short events, std::chrono::steady_clock::time_point deadline,
                    HangUp hang_up);

// errno in words, for the transports' errors ("connection refused (nothing listens on that
// port)", "address already in use"; strerror for the rest).
std::string errno_text(int error);

// host:port as an IPv4 address for a socket of `socktype` (SOCK_STREAM, SOCK_DGRAM); throws
// NetError "host:port: no such host (why)".
sockaddr_in resolve_ipv4(const std::string& host, std::uint16_t port, int socktype);

}  // namespace testbed::net
