#include "hal/link_fault.h"

#include <fmt/format.h>

namespace testbed::hal {

void LinkFault::set(std::string message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (message_.empty()) message_ = std::move(message);
}

std::string LinkFault::message() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return message_;
}

Result LinkFault::device_error(const std::string& device, const char* backend) const {
  const std::string f = message();
  if (f.empty()) return Result::ok();
  return Result::error(ErrorKind::fault, fmt::format("{} ({}): {}", device, backend, f));
}

Result link_error(const std::string& device, const char* backend, const std::string& why) {
  return Result::error(ErrorKind::connection, fmt::format("{} ({}): {}", device, backend, why));
}

}  // namespace testbed::hal
