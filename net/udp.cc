#include "net/udp.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "net/deadline.h"
#include "net/posix_io.h"

namespace testbed::net {

namespace {

using SteadyClock = std::chrono::steady_clock;

sockaddr_in to_sockaddr(const UdpEndpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(e.address);
  a.sin_port = htons(e.port);
  return a;
}

}  // namespace

std::string UdpEndpoint::to_string() const {
  return fmt::format("{}.{}.{}.{}:{}", (address >> 24) & 0xff, (address >> 16) & 0xff,
                     (address >> 8) & 0xff, address & 0xff, port);
}

UdpEndpoint resolve_udp(const std::string& host, std::uint16_t port) {
  const sockaddr_in a = resolve_ipv4(host, port, SOCK_DGRAM);
  return UdpEndpoint{ntohl(a.sin_addr.s_addr), port};
}

UdpSocket UdpSocket::bind(const std::string& host, std::uint16_t port) {
  const UdpEndpoint local = resolve_udp(host, port);
  Fd fd(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0));
  if (!fd) throw NetError(fmt::format("udp {}:{}: socket: {}", host, port, errno_text(errno)));
  const sockaddr_in addr = to_sockaddr(local);
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    throw NetError(fmt::format("udp {}:{}: cannot bind: {}", host, port, errno_text(errno)));
  }
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  ::getsockname(fd.get(), reinterpret_cast<sockaddr*>(&bound), &len);
  UdpSocket s;
  if (::pipe2(s.wake_pipe_, O_CLOEXEC | O_NONBLOCK) != 0) {
    throw NetError(fmt::format("udp {}:{}: pipe: {}", host, port, errno_text(errno)));
  }
  s.fd_ = std::move(fd);
  s.host_ = host;
  s.port_ = ntohs(bound.sin_port);
  return s;
}

void UdpSocket::close_pipe() {
  for (int& p : wake_pipe_) {
    if (p >= 0) ::close(p);
    p = -1;
  }
}

UdpSocket::~UdpSocket() { close_pipe(); }

UdpSocket::UdpSocket(UdpSocket&& o) noexcept
    : fd_(std::move(o.fd_)), host_(std::move(o.host_)), port_(o.port_) {
  wake_pipe_[0] = o.wake_pipe_[0];
  wake_pipe_[1] = o.wake_pipe_[1];
  o.wake_pipe_[0] = o.wake_pipe_[1] = -1;
}

UdpSocket& UdpSocket::operator=(UdpSocket&& o) noexcept {
  if (this != &o) {
    close_pipe();
    fd_ = std::move(o.fd_);
    host_ = std::move(o.host_);
    port_ = o.port_;
    wake_pipe_[0] = o.wake_pipe_[0];
    wake_pipe_[1] = o.wake_pipe_[1];
    o.wake_pipe_[0] = o.wake_pipe_[1] = -1;
  }
  return *this;
}

bool UdpSocket::send_to(const UdpEndpoint& to, const void* data, std::size_t n) {
  if (!fd_) return false;
  const sockaddr_in addr = to_sockaddr(to);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const ssize_t r = ::sendto(fd_.get(), data, n, MSG_DONTWAIT | MSG_NOSIGNAL,
                               reinterpret_cast<const sockaddr*>(&addr), sizeof addr);
    if (r == static_cast<ssize_t>(n)) return true;
    if (r < 0 && errno == EINTR) continue;
    // A full send buffer drops the datagram, as the network would: UDP never waits.
    return false;
  }
  return false;
}

IoStatus UdpSocket::receive(void* data, std::size_t capacity, std::size_t& got, UdpEndpoint& from,
                            Milliseconds timeout, bool* truncated) {
  got = 0;
  if (truncated) *truncated = false;
  if (!fd_) return IoStatus::closed;
  const auto deadline = SteadyClock::now() + timeout;
  for (int attempt = 0; attempt < 100000; ++attempt) {
    sockaddr_in peer{};
    socklen_t len = sizeof peer;
    const ssize_t r = ::recvfrom(fd_.get(), data, capacity, MSG_DONTWAIT | MSG_TRUNC,
                                 reinterpret_cast<sockaddr*>(&peer), &len);
    if (r >= 0) {
      got = std::min(static_cast<std::size_t>(r), capacity);
      if (truncated) *truncated = static_cast<std::size_t>(r) > capacity;
      from = UdpEndpoint{ntohl(peer.sin_addr.s_addr), ntohs(peer.sin_port)};
      return IoStatus::ok;
    }
    if (errno == EINTR) continue;
    // An ICMP "port unreachable" from an earlier send: not this receive's business.
    if (errno == ECONNREFUSED) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) return IoStatus::error;
    if (remaining_ms(deadline) <= 0) return IoStatus::timeout;
    pollfd p[2] = {{fd_.get(), POLLIN, 0}, {wake_pipe_[0], POLLIN, 0}};
    const int w = poll_until(p, wake_pipe_[0] >= 0 ? 2 : 1, deadline);
    if (w == 0) return IoStatus::timeout;
    if (w < 0) return IoStatus::error;
    if (p[1].revents & POLLIN) return IoStatus::closed;
    if (p[0].revents & (POLLERR | POLLNVAL)) {
      if (p[0].revents & POLLNVAL) return IoStatus::error;
      // POLLERR: a pending socket error (ICMP); read it off and go on waiting.
      int err = 0;
      socklen_t elen = sizeof err;
      ::getsockopt(fd_.get(), SOL_SOCKET, SO_ERROR, &err, &elen);
    }
  }
  return IoStatus::error;
}

void UdpSocket::shutdown() {
  if (wake_pipe_[1] >= 0) {
    const char c = 'x';
    [[maybe_unused]] const ssize_t r = ::write(wake_pipe_[1], &c, 1);
  }
}

}  // namespace testbed::net
