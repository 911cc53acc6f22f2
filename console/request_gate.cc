#include "console/request_gate.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <stdexcept>

namespace testbed::console {

namespace {

using Clock = std::chrono::steady_clock;

std::string lower_trimmed(std::string s) {
  const auto first = s.find_first_not_of(" \t");
  const auto last = s.find_last_not_of(" \t\r");
  s = first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return s;
}

// A last word to a client that is closed before a worker saw it (best effort: never waits).
void answer_and_close(int fd, const char* status_line) {
  const std::string reply =
      std::string("HTTP/1.1 ") + status_line + "\r\nConnection: close\r\nContent-Length: 0\r\n\r\n";
  (void)::send(fd, reply.data(), reply.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  ::close(fd);
}

}  // namespace

std::size_t request_head_end(const std::string& bytes) {
  const auto blank = bytes.find("\r\n\r\n");
  return blank == std::string::npos ? std::string::npos : blank + 4;
}

RequestPlan plan_request(const std::string& bytes, std::size_t head_end,
                         std::size_t max_body_bytes) {
  RequestPlan plan;
  std::size_t body = 0;
  bool has_length = false;
  std::size_t line_start = bytes.find("\r\n") + 2;  // past the request line
  while (line_start < head_end) {
    const std::size_t line_end = bytes.find("\r\n", line_start) + 2;
    const std::string line = bytes.substr(line_start, line_end - 2 - line_start);
    const std::size_t begin = line_start;
    line_start = line_end;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    // White space before the colon is refused (RFC 9112 5.1): httplib would not read such a
    // Content-Length as one, and the two must agree on where the request ends.
    if (colon > 0 && (line[colon - 1] == ' ' || line[colon - 1] == '\t')) {
      plan.refusal = "400 Bad Request";
      return plan;
    }
    const std::string name = lower_trimmed(line.substr(0, colon));
    const std::string value = lower_trimmed(line.substr(colon + 1));
    // A chunked body has no length to wait for: the console's clients (its page, curl) send
    // their small JSON with a Content-Length.
    if (name == "transfer-encoding") {
      plan.refusal = "411 Length Required";
      return plan;
    }
    if (name == "expect" && value == "100-continue") {
      plan.expect_begin = begin;
      plan.expect_end = line_end;
    }
    if (name == "content-length") {
      // A second Content-Length is refused (RFC 9112 6.3): the gate would count the last,
      // httplib reads the first, and a worker would wait on a body the gate never gathered.
      if (has_length || value.empty() || value.size() > 18 ||
          value.find_first_not_of("0123456789") != std::string::npos) {
        plan.refusal = "400 Bad Request";
        return plan;
      }
      body = std::stoull(value);
      has_length = true;
      if (body > max_body_bytes) {
        plan.refusal = "413 Payload Too Large";
        return plan;
      }
    }
  }
  plan.bytes = head_end + body;
  plan.add_zero_length = !has_length;
  return plan;
}

RequestGate::RequestGate(GateLimits limits, Serve serve)
    : limits_(limits), serve_(std::move(serve)) {
  wake_fd_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (wake_fd_ < 0) throw std::runtime_error("console: cannot make an eventfd");
  gatherer_ = std::thread([this] { gather_loop(); });
  for (int i = 0; i < limits_.workers; ++i) workers_.emplace_back([this] { worker_loop(); });
}

RequestGate::~RequestGate() {
  shutdown();
  ::close(wake_fd_);
}

void RequestGate::admit(int fd) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!shut_down_) {
      admitted_.push_back(fd);
      fd = -1;
    }
  }
  if (fd >= 0) {
    ::close(fd);
    return;
  }
  wake();
}

void RequestGate::wake() {
  const std::uint64_t one = 1;
  (void)::write(wake_fd_, &one, sizeof one);
}

void RequestGate::shutdown() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!shut_down_) {
      shut_down_ = true;
      // A worker removes its fd from in_service_ (under this lock) before closing it, so no fd
      // shut down here can be another connection's by then.
      for (int fd : in_service_) ::shutdown(fd, SHUT_RDWR);
      for (const GatedConnection& c : ready_) ::close(c.fd);
      ready_.clear();
      for (int fd : admitted_) ::close(fd);
      admitted_.clear();
    }
  }
  wake();
  ready_cv_.notify_all();
  if (gatherer_.joinable()) gatherer_.join();
  for (std::thread& t : workers_) {
    if (t.joinable()) t.join();
  }
}

bool RequestGate::gather(Waiting& w) {
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::recv(w.c.fd, buffer, sizeof buffer, MSG_DONTWAIT);
    if (n == 0) return false;  // gone before its request was complete
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno == EAGAIN || errno == EWOULDBLOCK;
    }
    w.c.received.append(buffer, static_cast<std::size_t>(n));
    if (w.need == 0) {
      const std::size_t head_end = request_head_end(w.c.received);
      if (head_end == std::string::npos) {
        if (w.c.received.size() <= limits_.max_head_bytes) continue;
        answer_and_close(w.c.fd, "431 Request Header Fields Too Large");
        w.c.fd = -1;
        return false;
      }
      if (head_end > limits_.max_head_bytes) {  // the head ended within the last read
        answer_and_close(w.c.fd, "431 Request Header Fields Too Large");
        w.c.fd = -1;
        return false;
      }
      const RequestPlan plan = plan_request(w.c.received, head_end, limits_.max_body_bytes);
      if (!plan.refusal.empty()) {
        answer_and_close(w.c.fd, plan.refusal.c_str());
        w.c.fd = -1;
        return false;
      }
      w.need = plan.bytes;
      if (plan.add_zero_length) {
        const std::string zero = "Content-Length: 0\r\n";
        w.c.received.insert(head_end - 2, zero);  // before the blank line
        w.need += zero.size();
      }
      if (plan.expect_begin != std::string::npos) {
        w.c.received.erase(plan.expect_begin, plan.expect_end - plan.expect_begin);
        w.need -= plan.expect_end - plan.expect_begin;
        const std::string go_on = "HTTP/1.1 100 Continue\r\n\r\n";
        (void)::send(w.c.fd, go_on.data(), go_on.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
      }
    }
    if (w.c.received.size() >= w.need) return true;
  }
}

void RequestGate::gather_loop() {
  std::vector<Waiting> waiting;  // this thread's own, in the order of accept
  std::vector<pollfd> polled;
  const auto drop = [](Waiting& w, const char* status_line) {
    if (w.c.fd >= 0) answer_and_close(w.c.fd, status_line);
    w.c.fd = -1;
  };
  for (;;) {
    std::size_t ready_count = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (shut_down_) break;
      for (int fd : admitted_) {
        waiting.push_back({GatedConnection{fd, {}, Clock::now() + limits_.request_deadline}, 0});
      }
      admitted_.clear();
      ready_count = ready_.size();
    }
    // Over the bound, the oldest go first: they have had the longest to send their request.
    const std::size_t total = waiting.size() + ready_count;
    const std::size_t excess = total > limits_.max_waiting ? total - limits_.max_waiting : 0;
    for (std::size_t i = 0; i < std::min(excess, waiting.size()); ++i) {
      drop(waiting[i], "503 Service Unavailable");
    }
    const auto now = Clock::now();
    auto next_deadline = now + std::chrono::seconds(1);
    for (Waiting& w : waiting) {
      if (w.c.fd >= 0 && w.c.deadline <= now) drop(w, "408 Request Timeout");
      if (w.c.fd >= 0) next_deadline = std::min(next_deadline, w.c.deadline);
    }
    std::erase_if(waiting, [](const Waiting& w) { return w.c.fd < 0; });

    polled.assign(1, pollfd{wake_fd_, POLLIN, 0});
    for (const Waiting& w : waiting) polled.push_back(pollfd{w.c.fd, POLLIN, 0});
    const auto wait_ms =
        std::chrono::ceil<std::chrono::milliseconds>(next_deadline - Clock::now()).count();
    if (::poll(polled.data(), polled.size(), static_cast<int>(std::max<long>(0, wait_ms))) <= 0) {
      continue;  // a deadline, or EINTR
    }
    if (polled[0].revents != 0) {
      std::uint64_t count = 0;
      (void)::read(wake_fd_, &count, sizeof count);
    }
    for (std::size_t i = 0; i < waiting.size(); ++i) {
      if (polled[i + 1].revents == 0) continue;
      Waiting& w = waiting[i];
      if (!gather(w)) {
        if (w.c.fd >= 0) ::close(w.c.fd);
        w.c.fd = -1;
      } else if (w.need > 0 && w.c.received.size() >= w.need) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (shut_down_) {
            ::close(w.c.fd);
          } else {
            ready_.push_back(w.c);
          }
        }
        ready_cv_.notify_one();
        w.c.fd = -1;
      }
    }
    std::erase_if(waiting, [](const Waiting& w) { return w.c.fd < 0; });
  }
  for (Waiting& w : waiting) {
    if (w.c.fd >= 0) ::close(w.c.fd);
  }
}

void RequestGate::worker_loop() {
  for (;;) {
    GatedConnection c;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      ready_cv_.wait(lock, [this] { return shut_down_ || !ready_.empty(); });
      if (shut_down_) return;
      c = std::move(ready_.front());
      ready_.pop_front();
      in_service_.insert(c.fd);
    }
    try {
      serve_(c);
    } catch (...) {
      // A handler's failure ends its connection, never the server.
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      in_service_.erase(c.fd);
    }
    ::shutdown(c.fd, SHUT_RDWR);
    ::close(c.fd);
  }
}

}  // namespace testbed::console
