#include "console/event_hub.h"

#include <algorithm>

namespace testbed::console {

EventHub::EventHub(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

void EventHub::publish(std::string type, std::string data) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    log_.push_back({next_seq_++, std::move(type), std::move(data)});
    while (log_.size() > capacity_) log_.pop_front();
  }
  changed_.notify_all();
}

std::vector<Event> EventHub::wait_after(std::uint64_t after_seq, std::chrono::milliseconds timeout,
                                        std::size_t max_events, bool* lost) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return closed_ || next_seq_ - 1 > after_seq; });
  std::vector<Event> out;
  if (lost) *lost = !log_.empty() && log_.front().seq > after_seq + 1;
  for (const Event& e : log_) {
    if (e.seq <= after_seq) continue;
    if (out.size() >= max_events) break;
    out.push_back(e);
  }
  return out;
}

std::uint64_t EventHub::last_seq() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return next_seq_ - 1;
}

void EventHub::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

bool EventHub::closed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return closed_;
}

std::string sse_message(const Event& e) {
  std::string m = "id: " + std::to_string(e.seq) + "\nevent: " + e.type + "\ndata: ";
  // SSE data ends at a newline: a newline inside (never in dumped JSON) would split it.
  for (char c : e.data) m += (c == '\n' || c == '\r') ? ' ' : c;
  m += "\n\n";
  return m;
}

}  // namespace testbed::console
