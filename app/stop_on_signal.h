#pragma once
// Ctrl-C (SIGINT), SIGTERM (what a test or a supervisor sends) and SIGHUP (the terminal closed,
// or the console that started the run died: its parent-death signal) as a request to stop, for
// the commands that must end cleanly: a run commands the robot to a safe stop and keeps its log,
// a virtual peer closes its sockets. The default actions of SIGINT and SIGTERM come back
// afterwards, so a second Ctrl-C during shutdown ends the process as usual.
//
// SIGHUP also means that nobody reads this process's output any more: its stdout and stderr
// are pointed at /dev/null, so the next line it prints does not kill it with SIGPIPE (a pipe
// whose reader is gone) before its safe stop and its files are done. That stays so for the rest
// of the process (install_hangup_handler).
#include <atomic>

namespace testbed::app {

// While alive, SIGINT, SIGTERM and SIGHUP set stop() instead of ending the process. One at a
// time: the flag is process-wide, as signal handlers are.
class StopOnSignal {
 public:
  StopOnSignal();   // clears the flag, then installs the handlers
  ~StopOnSignal();  // SIGINT and SIGTERM take their default actions again
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  const std::atomic<bool>& stop() const;
};

// SIGHUP: stdout and stderr to /dev/null, and a stop request for any StopOnSignal alive. For
// the whole process (main installs it first); a command with its own meaning for SIGHUP (the
// console) replaces it.
void install_hangup_handler();

}  // namespace testbed::app
