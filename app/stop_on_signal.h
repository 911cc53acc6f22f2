#pragma once
// Ctrl-C (SIGINT) and SIGTERM (what a test or a supervisor sends) as a request to stop, for the
// commands that must end cleanly: a run commands the robot to a safe stop and keeps its log, a
// virtual peer closes its sockets. The default actions come back afterwards, so a second
// Ctrl-C during shutdown ends the process as usual.
#include <atomic>

namespace testbed::app {

// While alive, SIGINT and SIGTERM set stop() instead of ending the process. One at a time:
// the flag is process-wide, as signal handlers are.
class StopOnSignal {
 public:
  StopOnSignal();   // clears the flag, then installs the handlers
  ~StopOnSignal();  // the default actions again
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  const std::atomic<bool>& stop() const;
};

}  // namespace testbed::app
