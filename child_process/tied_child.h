#pragma once
// A child process tied to its parent's life. In the child, before exec: the parent-death
// signal (PR_SET_PDEATHSIG), then a check that the parent has not already died (the signal is
// not sent for a death before the prctl), its own process group (a terminal's Ctrl-C reaches
// the parent, which stops the child itself; the parent can signal the child and whatever it
// starts as one group), default signal dispositions and an empty mask whatever the parent's,
// stdin from /dev/null and stdout/stderr where asked.
//
// CAUTION: Linux sends the parent-death signal when the THREAD that forked exits, not the
// process. Call spawn_tied_child from a thread that lives as long as the child: the one that
// reaps it (console/child_run.cc forks from its watcher thread, sweep/local_runner.cc from the
// thread that waits for all its children before returning).
#include <signal.h>
#include <sys/types.h>

#include <string>
#include <vector>

namespace testbed::child_process {

struct TiedChildSpec {
  std::vector<std::string> argv;  // argv[0]: the executable's path (not looked up in PATH)
  // Where stdout and stderr go: an open descriptor (dup2'd), else a file opened (created,
  // truncated) in the child, else the parent's own.
  int stdout_fd = -1;
  int stderr_fd = -1;
  std::string stdout_file;
  std::string stderr_file;
  // Descriptors the child keeps open across exec (a lock it holds for its whole life); every
  // other descriptor of the parent's that is close-on-exec stays closed.
  std::vector<int> inherited_fds;
  // What the child gets when its parent's forking thread ends. SIGTERM: `testbed run` stops
  // the robot safely, keeps its log and exits 130.
  int parent_death_signal = SIGTERM;
};

// `program` as exec would find it: itself when it names a path (has a '/'), else the first
// executable file of that name in PATH's folders (an empty entry: the working folder); empty
// when there is none. Done in the parent because the child, between fork and exec, may only
// make async-signal-safe calls, and execvp, which would search PATH there, is not one.
std::string find_on_path(const std::string& program);

// Forks and execs `spec`; the child's pid. Throws std::system_error when fork fails or the
// child cannot exec (the child is reaped before the throw; the message names argv[0]).
pid_t spawn_tied_child(const TiedChildSpec& spec);

// `sig` to the child's process group (the child and whatever it started), or to the child
// alone if it has not made its group yet. Only for a child not yet reaped: until then its pid,
// and so its group's id, cannot be reused.
void signal_child_group(pid_t child, int sig);

}  // namespace testbed::child_process
