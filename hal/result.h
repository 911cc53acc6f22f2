#pragma once
// Outcome of a HAL call. Devices never throw across the HAL: they return an error with a
// message and go to the fault state, so the task above can command a safe stop and keep logs.
#include <string>

namespace testbed::hal {

enum class ErrorKind {
  none,
  refused,      // the call is not allowed in the current lifecycle state
  bad_command,  // NaN, outside the joint limits, over the speed limit
  fault,        // the device or the simulation failed (protective stop, unstable sim)
  connection,   // lost link to the hardware
  // The device's source has no more states: a replayed recording's last row was played. Not a
  // failure: the loop ends the run as completed.
  end_of_recording,
};

struct Result {
  ErrorKind kind = ErrorKind::none;
  std::string message;

  static Result ok() { return {}; }
  static Result error(ErrorKind k, std::string msg) { return {k, std::move(msg)}; }
  bool is_ok() const { return kind == ErrorKind::none; }
  explicit operator bool() const { return is_ok(); }
};

}  // namespace testbed::hal
