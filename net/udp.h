#pragma once
// UDP for ABB's EGM (the PC is the server: the robot controller sends first, the PC answers each
// datagram to its sender) and for the virtual IRC5 that plays the robot's end. Every receive is
// bounded by a timeout (poll), so a silent peer is a timeout after a known time, never a hang.
//
// Written on POSIX sockets rather than Asio, for the reasons tcp.h gives: one thread per socket
// that blocks with a deadline is poll() plus recvfrom/sendto; Asio's synchronous calls have no
// timeouts and its asynchronous model would add an io_context and handlers for nothing. IPv4
// only, as EGM's UdpUc device configuration is (an IPv4 remote address).
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "net/tcp.h"

namespace testbed::net {

// An IPv4 address and port, as the socket layer sees it (network details kept out of headers).
struct UdpEndpoint {
  std::uint32_t address = 0;  // host byte order (127.0.0.1 = 0x7f000001)
  std::uint16_t port = 0;
  bool operator==(const UdpEndpoint&) const = default;
  std::string to_string() const;  // "127.0.0.1:6510"
};

// Throws NetError naming host:port ("no such host").
UdpEndpoint resolve_udp(const std::string& host, std::uint16_t port);

class UdpSocket {
 public:
  // Binds host:port (port 0 picks a free one; local_port() tells which). Throws NetError
  // ("address already in use").
  static UdpSocket bind(const std::string& host, std::uint16_t port);

  std::uint16_t local_port() const { return port_; }
  const std::string& host() const { return host_; }
  bool is_open() const { return static_cast<bool>(fd_); }

  // One datagram; false when the socket could not send it (the peer's port closed shows as a
  // later ECONNREFUSED on Linux, reported as an error by receive()).
  bool send_to(const UdpEndpoint& to, const void* data, std::size_t n);
  bool send_to(const UdpEndpoint& to, std::string_view bytes) {
    return send_to(to, bytes.data(), bytes.size());
  }

  // One datagram of at most `capacity` bytes into `data` (a longer one is cut: `truncated` is
  // set), its sender in `from`. ok, timeout, or error (closed socket).
  IoStatus receive(void* data, std::size_t capacity, std::size_t& got, UdpEndpoint& from,
                   Milliseconds timeout, bool* truncated = nullptr);

  // Wakes a thread blocked in receive() (it sees `closed`).
  void shutdown();
  void close() { fd_.reset(); }

 private:
  void close_pipe();
  Fd fd_;
  int wake_pipe_[2] = {-1, -1};
  std::string host_;
  std::uint16_t port_ = 0;

 public:
  UdpSocket() = default;
  ~UdpSocket();
  UdpSocket(UdpSocket&& o) noexcept;
  UdpSocket& operator=(UdpSocket&& o) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
};

}  // namespace testbed::net
