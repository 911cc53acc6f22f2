#pragma once
// The console's live updates, fanned out to every page that listens (Server-Sent Events): a
// bounded log of numbered events. Producers (the run's tailer and supervisor) publish; each
// listener waits for the events after the last one it sent. A listener that falls further
// behind than the log holds is told so (it reloads the state) instead of the log growing.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

namespace testbed::console {

struct Event {
  std::uint64_t seq = 0;
  std::string type;  // the SSE event name: state, samples, capture, ink, frame, output
  std::string data;  // one line of JSON
};

class EventHub {
 public:
  explicit EventHub(std::size_t capacity = 4096);
  void publish(std::string type, std::string data);
  // Events after `after_seq`, at most `max_events`, waiting up to `timeout` for the first.
  // `lost` is set when events after `after_seq` were already dropped from the log.
  std::vector<Event> wait_after(std::uint64_t after_seq, std::chrono::milliseconds timeout,
                                std::size_t max_events, bool* lost);
  std::uint64_t last_seq() const;
  // Wakes every waiter; they see closed() and end their streams.
  void close();
  bool closed() const;

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Event> log_;
  std::uint64_t next_seq_ = 1;
  bool closed_ = false;
};

// One SSE message: "event: TYPE\ndata: DATA\n\n" (DATA must be one line: JSON is).
std::string sse_message(const Event& e);

}  // namespace testbed::console
