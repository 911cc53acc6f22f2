#pragma once
// A deadline as poll()'s timeout: what the bounded waits of tcp.cc and fd_io.cc both need.
#include <chrono>

namespace testbed::net {

// Milliseconds left until `deadline`, 0 once it has passed (poll() then returns at once).
inline int remaining_ms(std::chrono::steady_clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                        deadline - std::chrono::steady_clock::now())
                        .count();
  return left > 0 ? static_cast<int>(left) : 0;
}

}  // namespace testbed::net
