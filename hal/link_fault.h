#pragma once
// How a robot controller's link turns into a device error, the same for every backend that
// streams from one (ur, abb): the connection's receive thread sets the first fault it sees (the
// link lost, malformed data, the robot stopped or powered off), and each device sharing the
// connection (an arm, its force sensor) reports it from the control thread as its own fault,
// "DEVICE (BACKEND): what happened". The first fault wins: what follows it is its consequence.
#include <mutex>
#include <string>

#include "hal/result.h"

namespace testbed::hal {

class LinkFault {
 public:
  // Kept only while no fault is there yet. Thread-safe, as are the calls below.
  void set(std::string message);
  std::string message() const;  // empty while none
  bool empty() const { return message().empty(); }
  // Result::ok while none; else the fault as `device`'s (ErrorKind::fault).
  Result device_error(const std::string& device, const char* backend) const;

 private:
  mutable std::mutex mutex_;
  std::string message_;
};

// The connection could not be opened or a command not sent: ErrorKind::connection,
// "DEVICE (BACKEND): why".
Result link_error(const std::string& device, const char* backend, const std::string& why);

}  // namespace testbed::hal
