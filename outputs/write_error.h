#pragma once
// A file of the run could not be written (disk full, permission, a removed folder). Thrown where
// a write fails in the middle of the motion (a capture's PNG), so the run's end can tell an I/O
// error (its own outcome and exit code) from a fault of the robot or the code.
#include <stdexcept>
#include <string>

namespace testbed::outputs {

class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace testbed::outputs
