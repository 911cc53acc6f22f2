#pragma once
// The connection handlers of one listening port: each on its own thread, at most `max_live` at
// once. A handler that returned (its client hung up, its request missed its deadline, the
// controller stopped) is joined the next time the pool is reaped, so a thread's stack (8 MB of
// address space), its socket and its state last as long as its connection and no longer. The
// bound counts live connections only: a controller serves any number of clients over its
// lifetime, a bounded number at once.
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <utility>

namespace testbed::virtual_peer::ur {

class ConnectionPool {
 public:
  // on_error: what a handler threw (its connection ends; the pool and the others go on).
  ConnectionPool(std::size_t max_live, std::function<void(const std::string&)> on_error);
  ~ConnectionPool() { join_all(); }
  ConnectionPool(const ConnectionPool&) = delete;
  ConnectionPool& operator=(const ConnectionPool&) = delete;

  // Runs `handler` (move-only is fine) on a new thread unless `max_live` handlers are running;
  // false when refused (at the bound, or no thread could be made). Reaps first.
  template <class Handler>
  bool try_run(Handler handler);
  // Joins the handlers that returned; the number still running.
  std::size_t reap();
  std::size_t live();
  std::size_t max_live() const { return max_live_; }
  // Joins every handler: they must have been told to end (the controller stopped serving).
  void join_all();

 private:
  struct Entry {
    std::thread thread;
    std::shared_ptr<std::atomic<bool>> done;
  };

  const std::size_t max_live_;
  std::function<void(const std::string&)> on_error_;
  std::mutex mutex_;
  std::list<Entry> handlers_;
};

template <class Handler>
bool ConnectionPool::try_run(Handler handler) {
  reap();
  std::lock_guard<std::mutex> lock(mutex_);
  if (handlers_.size() >= max_live_) return false;
  auto done = std::make_shared<std::atomic<bool>>(false);
  try {
    std::thread thread([h = std::move(handler), done, this]() mutable {
      try {
        h();
      } catch (const std::exception& e) {
        on_error_(e.what());
      }
      {
        // The handler's captures (its socket, its session) go now, on its own thread, not when
        // the pool gets round to joining it.
        Handler spent = std::move(h);
      }
      done->store(true);
    });
    handlers_.push_back({std::move(thread), std::move(done)});
  } catch (const std::system_error& e) {
    // No thread to be had (the process's limit): refused like a connection over the bound.
    on_error_(std::string("no thread for a connection: ") + e.what());
    return false;
  }
  return true;
}

}  // namespace testbed::virtual_peer::ur
