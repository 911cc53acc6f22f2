#pragma once
// How the `testbed virtual ...` commands run once their peer serves: until Ctrl-C (SIGINT),
// SIGTERM (what a test or a supervisor sends) or a duration, the default signal actions back
// afterwards so a second Ctrl-C during shutdown ends the process as usual.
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

// Returns once SIGINT or SIGTERM came or `duration_s` passed (0: no limit), looking every
// 20 ms; the peer runs on its own threads meanwhile.
void run_until_stopped(double duration_s);

}  // namespace testbed::app
