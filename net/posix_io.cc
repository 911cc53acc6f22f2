#include "net/posix_io.h"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <netdb.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>

#include "net/deadline.h"

namespace testbed::net {

int poll_until(pollfd* fds, nfds_t count, std::chrono::steady_clock::time_point deadline) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const int r = ::poll(fds, count, remaining_ms(deadline));
    if (r >= 0 || errno != EINTR) return r;
  }
  return -1;  // interrupted a thousand times: a signal storm, reported as an error
}

IoStatus wait_ready(int fd, short events, std::chrono::steady_clock::time_point deadline,
                    HangUp hang_up) {
  pollfd p{fd, events, 0};
  const int r = poll_until(&p, 1, deadline);
  if (r == 0) return IoStatus::timeout;
  if (r < 0 || (p.revents & POLLNVAL)) return IoStatus::error;
  if (hang_up == HangUp::socket) return (p.revents & POLLERR) ? IoStatus::error : IoStatus::ok;
  if ((p.revents & (POLLHUP | POLLERR)) && !(p.revents & events)) return IoStatus::closed;
  return IoStatus::ok;
}

std::string errno_text(int error) {
  switch (error) {
    case ECONNREFUSED:
      return "connection refused (nothing listens on that port)";
    case ETIMEDOUT:
      return "timed out";
    case EHOSTUNREACH:
      return "host unreachable";
    case ENETUNREACH:
      return "network unreachable";
    case EADDRINUSE:
      return "address already in use";
    case EADDRNOTAVAIL:
      return "address not available on this machine";
    case EACCES:
      return "permission denied (a port below 1024 needs root)";
    default:
      return std::strerror(error);
  }
}

sockaddr_in resolve_ipv4(const std::string& host, std::uint16_t port, int socktype) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = socktype;
  addrinfo* found = nullptr;
  const int r = ::getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (r != 0 || !found) {
    throw NetError(fmt::format("{}:{}: no such host ({})", host, port, ::gai_strerror(r)));
  }
  sockaddr_in addr = *reinterpret_cast<const sockaddr_in*>(found->ai_addr);
  ::freeaddrinfo(found);
  addr.sin_port = htons(port);
  return addr;
}

}  // namespace testbed::net
