#pragma once
// TCP for the backends and the virtual peers: blocking sockets whose every wait is bounded by
// a timeout (poll), so a silent or vanished peer is an error after a known time, never a hang.
//
// Written on POSIX sockets rather than Asio: each connection here is served by one thread that
// blocks with a deadline, which is poll() plus read/write; Asio's synchronous calls have no
// timeouts and its asynchronous model would add an io_context and handlers to code that needs
// neither. Servers bind 127.0.0.1 unless told otherwise; port 0 picks a free port.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace testbed::net {

using Milliseconds = std::chrono::milliseconds;

// A socket call failed: `what()` names the address and the cause in words ("connection
// refused", "timed out", "no such host").
class NetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class IoStatus { ok, timeout, closed, error };
const char* to_string(IoStatus s);

// An owned file descriptor.
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(Fd&& o) noexcept : fd_(o.release()) {}
  Fd& operator=(Fd&& o) noexcept;
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  int release();
  void reset();
  explicit operator bool() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

class TcpStream {
 public:
  TcpStream() = default;
  explicit TcpStream(Fd fd) : fd_(std::move(fd)) {}
  // Throws NetError naming host:port and the cause.
  static TcpStream connect(const std::string& host, std::uint16_t port, Milliseconds timeout);

  // Exactly n bytes, or the reason it could not (the bytes read so far are then lost).
  IoStatus read_exact(void* data, std::size_t n, Milliseconds timeout);
  // Whatever is there (at least one byte), up to n; `got` is set.
  IoStatus read_some(void* data, std::size_t n, std::size_t& got, Milliseconds timeout);
  IoStatus write_all(const void* data, std::size_t n, Milliseconds timeout);
  IoStatus write_all(std::string_view s, Milliseconds timeout) {
    return write_all(s.data(), s.size(), timeout);
  }
  // Wakes a thread blocked on this stream (it sees `closed`), without freeing the descriptor.
  void shutdown();
  void close() { fd_.reset(); }
  bool is_open() const { return static_cast<bool>(fd_); }
  std::string peer() const;  // "127.0.0.1:40122"

 private:
  Fd fd_;
};

// Lines ending in '\n' ('\r' before it dropped), as the dashboard server speaks. A line longer
// than max_length is an error (a peer that never sends a newline cannot grow the buffer).
class LineReader {
 public:
  explicit LineReader(TcpStream& stream, std::size_t max_length = 4096)
      : stream_(stream), max_length_(max_length) {}
  IoStatus read_line(std::string& line, Milliseconds timeout);

 private:
  TcpStream& stream_;
  std::size_t max_length_;
  std::string buffer_;
};

class TcpListener {
 public:
  // Throws NetError (address in use, cannot bind).
  static TcpListener bind(const std::string& host, std::uint16_t port);
  std::uint16_t port() const { return port_; }
  const std::string& host() const { return host_; }
  // A connection, or nullopt when none came within the timeout.
  std::optional<TcpStream> accept(Milliseconds timeout);
  void close() { fd_.reset(); }

 private:
  Fd fd_;
  std::string host_;
  std::uint16_t port_ = 0;
};

// True when the address is a loopback one (127.0.0.0/8, localhost, ::1).
bool is_loopback(const std::string& host);

}  // namespace testbed::net
