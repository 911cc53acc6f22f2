#include "virtual/ur/connection_pool.h"

namespace testbed::virtual_peer::ur {

ConnectionPool::ConnectionPool(std::size_t max_live,
                               std::function<void(const std::string&)> on_error)
    : max_live_(max_live), on_error_(std::move(on_error)) {}

std::size_t ConnectionPool::reap() {
  std::list<Entry> finished;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = handlers_.begin(); it != handlers_.end();) {
      auto next = std::next(it);
      if (it->done->load()) finished.splice(finished.end(), handlers_, it);
      it = next;
    }
  }
  // Joined outside the lock: a finished handler is past its last statement, so this is quick.
  for (Entry& e : finished) e.thread.join();
  std::lock_guard<std::mutex> lock(mutex_);
  return handlers_.size();
}

std::size_t ConnectionPool::live() { return reap(); }

void ConnectionPool::join_all() {
  std::list<Entry> all;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    all.swap(handlers_);
  }
  for (Entry& e : all) {
    if (e.thread.joinable()) e.thread.join();
  }
}

}  // namespace testbed::virtual_peer::ur
