#include "console/gated_http_server.h"

#include <fcntl.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

namespace testbed::console {

namespace {

using Clock = std::chrono::steady_clock;

// httplib's accept loop enqueues process_and_close_socket(sock) for each connection: run it
// right there, as it only hands the socket to the gate.
class InlineQueue : public httplib::TaskQueue {
 public:
  void enqueue(std::function<void()> fn) override { fn(); }
  void shutdown() override {}
};

// True when `fd` is ready for `events` within `wait` (never negative).
bool wait_for(int fd, short events, Clock::duration wait) {
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(wait).count();
  pollfd p{fd, events, 0};
  for (;;) {
    const int n = ::poll(&p, 1, static_cast<int>(std::clamp<long>(ms, 0, 60000)));
    if (n < 0 && errno == EINTR) continue;  // at worst one more full wait, still bounded
    return n > 0;
  }
}

void ip_and_port(const sockaddr_storage& a, std::string& ip, int& port) {
  char text[INET6_ADDRSTRLEN] = {};
  if (a.ss_family == AF_INET) {
    const auto& v4 = reinterpret_cast<const sockaddr_in&>(a);
    ::inet_ntop(AF_INET, &v4.sin_addr, text, sizeof text);
    port = ntohs(v4.sin_port);
  } else if (a.ss_family == AF_INET6) {
    const auto& v6 = reinterpret_cast<const sockaddr_in6&>(a);
    ::inet_ntop(AF_INET6, &v6.sin6_addr, text, sizeof text);
    port = ntohs(v6.sin6_port);
  }
  ip = text;
}

// The gathered bytes first, then the socket; a read waits at most the read timeout and never
// past the request's deadline. Writes wait at most the write timeout each (an event stream
// writes for as long as the page listens: it has no deadline).
class GatedStream : public httplib::Stream {
 public:
  GatedStream(GatedConnection& c, Clock::duration read_timeout, Clock::duration write_timeout)
      : c_(c), read_timeout_(read_timeout), write_timeout_(write_timeout) {}

  bool is_readable() const override {
    if (offset_ < c_.received.size()) return true;
    const auto left = c_.deadline - Clock::now();
    return left > Clock::duration::zero() && wait_for(c_.fd, POLLIN, std::min(read_timeout_, left));
  }
  bool is_writable() const override { return wait_for(c_.fd, POLLOUT, write_timeout_); }

  ssize_t read(char* ptr, size_t size) override {
    if (offset_ < c_.received.size()) {
      const std::size_t n = std::min(size, c_.received.size() - offset_);
      std::memcpy(ptr, c_.received.data() + offset_, n);
      offset_ += n;
      return static_cast<ssize_t>(n);
    }
    for (;;) {
      if (!is_readable()) return -1;  // the deadline, or the read timeout
      const ssize_t n = ::recv(c_.fd, ptr, size, MSG_DONTWAIT);
      if (n >= 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) return n;
    }
  }

  ssize_t write(const char* ptr, size_t size) override {
    const auto until = Clock::now() + write_timeout_;
    for (;;) {
      if (!wait_for(c_.fd, POLLOUT, until - Clock::now())) return -1;
      const ssize_t n = ::send(c_.fd, ptr, size, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n >= 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) return n;
    }
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    if (::getpeername(c_.fd, reinterpret_cast<sockaddr*>(&a), &len) == 0) ip_and_port(a, ip, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    if (::getsockname(c_.fd, reinterpret_cast<sockaddr*>(&a), &len) == 0) ip_and_port(a, ip, port);
  }
  socket_t socket() const override { return c_.fd; }

 private:
  GatedConnection& c_;
  std::size_t offset_ = 0;
  const Clock::duration read_timeout_, write_timeout_;
};

}  // namespace

GatedHttpServer::GatedHttpServer(GateLimits limits)
    : gate_(limits, [this](GatedConnection& c) { serve(c); }) {
  new_task_queue = [] { return new InlineQueue(); };
  // httplib 0.11 makes its sockets without close-on-exec: a run started from the console would
  // inherit the listening socket (a console restarted while the run stops could not bind) and
  // every client connection open at the fork (a refusal's close would not reach the client).
  set_socket_options([](socket_t sock) {
    httplib::default_socket_options(sock);
    ::fcntl(sock, F_SETFD, FD_CLOEXEC);
  });
}

GatedHttpServer::~GatedHttpServer() { gate_.shutdown(); }  // its workers use this server

void GatedHttpServer::stop_connections() { gate_.shutdown(); }

bool GatedHttpServer::process_and_close_socket(socket_t sock) {
  ::fcntl(sock, F_SETFD, FD_CLOEXEC);  // accept() gave it without (see the constructor)
  gate_.admit(sock);
  return true;
}

void GatedHttpServer::serve(GatedConnection& connection) {
  const auto read_timeout =
      std::chrono::seconds(read_timeout_sec_) + std::chrono::microseconds(read_timeout_usec_);
  const auto write_timeout =
      std::chrono::seconds(write_timeout_sec_) + std::chrono::microseconds(write_timeout_usec_);
  GatedStream stream(connection, read_timeout, write_timeout);
  bool connection_closed = false;
  process_request(stream, /*close_connection=*/true, connection_closed, nullptr);
}

}  // namespace testbed::console
