#include "net/tcp.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "net/deadline.h"
#include "net/posix_io.h"

namespace testbed::net {

namespace {

using SteadyClock = std::chrono::steady_clock;

}  // namespace

const char* to_string(IoStatus s) {
  switch (s) {
    case IoStatus::ok:
      return "ok";
    case IoStatus::timeout:
      return "timed out";
    case IoStatus::closed:
      return "connection closed by the peer";
    case IoStatus::error:
      return "socket error";
  }
  return "?";
}

Fd& Fd::operator=(Fd&& o) noexcept {
  if (this != &o) {
    reset();
    fd_ = o.release();
  }
  return *this;
}

int Fd::release() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

void Fd::reset() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

TcpStream TcpStream::connect(const std::string& host, std::uint16_t port, Milliseconds timeout) {
  const sockaddr_in addr = resolve_ipv4(host, port, SOCK_STREAM);
  Fd fd(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0));
  if (!fd) throw NetError(fmt::format("{}:{}: socket: {}", host, port, errno_text(errno)));
  const auto deadline = SteadyClock::now() + timeout;
  if (::connect(fd.get(), reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    if (errno != EINPROGRESS) {
      throw NetError(fmt::format("{}:{}: {}", host, port, errno_text(errno)));
    }
    const IoStatus ready = wait_ready(fd.get(), POLLOUT, deadline, HangUp::socket);
    if (ready == IoStatus::timeout) {
      throw NetError(fmt::format("{}:{}: no answer within {} ms (host down or filtered)", host,
                                 port, timeout.count()));
    }
    int err = 0;
    socklen_t len = sizeof err;
    ::getsockopt(fd.get(), SOL_SOCKET, SO_ERROR, &err, &len);
    if (err != 0) throw NetError(fmt::format("{}:{}: {}", host, port, errno_text(err)));
  }
  // Small packets, sent now: a servo target must not wait for Nagle's coalescing.
  const int one = 1;
  ::setsockopt(fd.get(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return TcpStream(std::move(fd));
}

IoStatus TcpStream::read_some(void* data, std::size_t n, std::size_t& got, Milliseconds timeout) {
  got = 0;
  if (!fd_) return IoStatus::closed;
  const auto deadline = SteadyClock::now() + timeout;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const ssize_t r = ::recv(fd_.get(), data, n, MSG_DONTWAIT);
    if (r > 0) {
      got = static_cast<std::size_t>(r);
      return IoStatus::ok;
    }
    if (r == 0) return IoStatus::closed;
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) {
      return errno == ECONNRESET ? IoStatus::closed : IoStatus::error;
    }
    if (const IoStatus w = wait_ready(fd_.get(), POLLIN, deadline, HangUp::socket);
        w != IoStatus::ok)
      return w;
  }
  return IoStatus::error;
}

IoStatus TcpStream::read_exact(void* data, std::size_t n, Milliseconds timeout) {
  auto* bytes = static_cast<unsigned char*>(data);
  const auto deadline = SteadyClock::now() + timeout;
  std::size_t done = 0;
  while (done < n) {
    std::size_t got = 0;
    const IoStatus s = read_some(bytes + done, n - done, got, Milliseconds(remaining_ms(deadline)));
    if (s != IoStatus::ok) return s;
    done += got;
  }
  return IoStatus::ok;
}

IoStatus TcpStream::write_all(const void* data, std::size_t n, Milliseconds timeout) {
  if (!fd_) return IoStatus::closed;
  const auto* bytes = static_cast<const unsigned char*>(data);
  const auto deadline = SteadyClock::now() + timeout;
  std::size_t done = 0;
  for (int attempt = 0; done < n && attempt < 100000; ++attempt) {
    const ssize_t r = ::send(fd_.get(), bytes + done, n - done, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (r > 0) {
      done += static_cast<std::size_t>(r);
      continue;
    }
    if (r < 0 && errno == EINTR) continue;
    if (r < 0 && (errno == EPIPE || errno == ECONNRESET)) return IoStatus::closed;
    if (r < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return IoStatus::error;
    if (const IoStatus w = wait_ready(fd_.get(), POLLOUT, deadline, HangUp::socket);
        w != IoStatus::ok)
      return w;
  }
  return done == n ? IoStatus::ok : IoStatus::error;
}

void TcpStream::shutdown() {
  if (fd_) ::shutdown(fd_.get(), SHUT_RDWR);
}

std::string TcpStream::peer() const {
  sockaddr_in addr{};
  socklen_t len = sizeof addr;
  if (!fd_ || ::getpeername(fd_.get(), reinterpret_cast<sockaddr*>(&addr), &len) != 0) return "?";
  char text[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &addr.sin_addr, text, sizeof text);
  return fmt::format("{}:{}", text, ntohs(addr.sin_port));
}

IoStatus LineReader::read_line(std::string& line, Milliseconds timeout) {
  const auto deadline = SteadyClock::now() + timeout;
  for (int attempt = 0; attempt < 100000; ++attempt) {
    if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
      line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return IoStatus::ok;
    }
    if (buffer_.size() > max_length_) return IoStatus::error;
    char chunk[512];
    std::size_t got = 0;
    const IoStatus s =
        stream_.read_some(chunk, sizeof chunk, got, Milliseconds(remaining_ms(deadline)));
    if (s != IoStatus::ok) return s;
    buffer_.append(chunk, got);
  }
  return IoStatus::error;
}

TcpListener TcpListener::bind(const std::string& host, std::uint16_t port) {
  const sockaddr_in addr = resolve_ipv4(host, port, SOCK_STREAM);
  Fd fd(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0));
  if (!fd) throw NetError(fmt::format("{}:{}: socket: {}", host, port, errno_text(errno)));
  const int one = 1;
  ::setsockopt(fd.get(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    throw NetError(fmt::format("{}:{}: cannot listen: {}", host, port, errno_text(errno)));
  }
  if (::listen(fd.get(), 8) != 0) {
    throw NetError(fmt::format("{}:{}: listen: {}", host, port, errno_text(errno)));
  }
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  ::getsockname(fd.get(), reinterpret_cast<sockaddr*>(&bound), &len);
  TcpListener l;
  l.fd_ = std::move(fd);
  l.host_ = host;
  l.port_ = ntohs(bound.sin_port);
  return l;
}

std::optional<TcpStream> TcpListener::accept(Milliseconds timeout) {
  if (!fd_) return std::nullopt;
  const auto deadline = SteadyClock::now() + timeout;
  if (wait_ready(fd_.get(), POLLIN, deadline, HangUp::socket) != IoStatus::ok) return std::nullopt;
  Fd client(::accept4(fd_.get(), nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK));
  if (!client) return std::nullopt;
  const int one = 1;
  ::setsockopt(client.get(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return TcpStream(std::move(client));
}

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

}  // namespace testbed::net
