#pragma once
// The console's front door: a connection gets one of the server's few workers only once its
// whole request is here. One thread gathers every accepted connection's bytes (poll) until the
// request head, and the body its Content-Length announces, have arrived; a connection that has
// not sent them by its deadline (counted from accept, not restarted by each byte) is closed
// there. So clients that send a byte a second (Slowloris) hold a buffer each, never a worker,
// and the operator's Stop is served while they drip (issue 27, item 4).
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace testbed::console {

struct GateLimits {
  std::chrono::milliseconds request_deadline{10000};  // accept -> the whole request
  std::size_t max_waiting = 256;       // connections still sending, or waiting for a worker
  std::size_t max_head_bytes = 16384;  // request line and headers
  std::size_t max_body_bytes = 65536;  // a longer announced body is refused (413)
  int workers = 16;
};

// A connection whose request has arrived (`received`: its first bytes, at least the head).
struct GatedConnection {
  int fd = -1;
  std::string received;
  std::chrono::steady_clock::time_point deadline;  // for reading the rest of the request
};

// Where the request head ends (past its blank line), or npos while it has not all arrived.
std::size_t request_head_end(const std::string& bytes);

// What the gate does with a request whose head has arrived: gather `bytes` in all (the head
// and the body its Content-Length announces) before a worker takes it, or answer `refusal` (a
// status line) and close. Every connection a worker takes thus has its whole request here.
struct RequestPlan {
  std::size_t bytes = 0;
  std::string refusal;  // "413 Payload Too Large", "411 Length Required" (chunked), "400 ..."
  // "Expect: 100-continue": the client sends its body only after "100 Continue", which the gate
  // sends; the line [begin, end) is taken out of the head so the worker does not send another.
  std::size_t expect_begin = std::string::npos, expect_end = std::string::npos;
  // No Content-Length (nor chunked): the body is empty (RFC 9112 6.3); said in the head, or the
  // worker's httplib would read a POST's body until the client closes.
  bool add_zero_length = false;
};
RequestPlan plan_request(const std::string& bytes, std::size_t head_end,
                         std::size_t max_body_bytes);

class RequestGate {
 public:
  // Runs on a worker for each gathered connection; the gate shuts down and closes its fd after.
  using Serve = std::function<void(GatedConnection&)>;

  RequestGate(GateLimits limits, Serve serve);
  ~RequestGate();
  RequestGate(const RequestGate&) = delete;
  RequestGate& operator=(const RequestGate&) = delete;

  // Takes an accepted connection (and owns its fd); from any thread. After shutdown() the fd is
  // closed at once.
  void admit(int fd);
  // Closes the connections not yet served, ends those in service (their sockets shut down, so
  // reads and writes return at once) and joins the threads. Idempotent.
  void shutdown();

 private:
  struct Waiting {
    GatedConnection c;
    std::size_t need = 0;  // bytes to gather; 0 while the head is incomplete
  };
  void gather_loop();
  void worker_loop();
  void wake();
  // Reads what `w` has sent; false when it is to be closed (gone, or refused and answered).
  bool gather(Waiting& w);

  const GateLimits limits_;
  const Serve serve_;
  int wake_fd_ = -1;  // eventfd: a new connection or shutdown

  std::mutex mutex_;  // everything below
  std::condition_variable ready_cv_;
  bool shut_down_ = false;
  std::vector<int> admitted_;          // accepted, not yet seen by the gathering thread
  std::deque<GatedConnection> ready_;  // gathered, waiting for a worker
  std::set<int> in_service_;           // fds a worker is serving (shut down on shutdown())
  std::thread gatherer_;
  std::vector<std::thread> workers_;
};

}  // namespace testbed::console
