#pragma once
// Which processes are alive, from /proc, for the tests that a child dies with its parent. A
// zombie counts as ended: it has exited and waits for whoever reaps it (an orphan's new
// parent, PID 1 or a subreaper, may take seconds to). Every wait is bounded.
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace testbed::process_watch {

struct ProcStat {
  char state = '?';
  pid_t ppid = 0;
};

// /proc/<pid>/stat's state and parent; nullopt when there is no such process.
inline std::optional<ProcStat> proc_stat(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto paren = text.rfind(')');  // the command name may hold spaces and parentheses
  if (paren == std::string::npos) return std::nullopt;
  std::istringstream rest(text.substr(paren + 1));
  ProcStat s;
  rest >> s.state >> s.ppid;
  if (!rest) return std::nullopt;
  return s;
}

inline bool has_ended(pid_t pid) {
  const std::optional<ProcStat> s = proc_stat(pid);
  return !s || s->state == 'Z' || s->state == 'X';
}

// The live (not zombie) children of `parent`.
inline std::vector<pid_t> live_children_of(pid_t parent) {
  std::vector<pid_t> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(name));
    const std::optional<ProcStat> s = proc_stat(pid);
    if (s && s->ppid == parent && s->state != 'Z' && s->state != 'X') found.push_back(pid);
  }
  return found;
}

// Waits up to `timeout` for `n` live children of `parent`; them, or fewer at the timeout.
inline std::vector<pid_t> wait_for_children(pid_t parent, std::size_t n,
                                            std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<pid_t> c = live_children_of(parent);
  while (c.size() < n && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    c = live_children_of(parent);
  }
  return c;
}

// Waits up to `timeout` for every pid to end; the seconds it took, or nullopt if some live on.
inline std::optional<double> wait_until_ended(const std::vector<pid_t>& pids,
                                              std::chrono::milliseconds timeout) {
  const auto t0 = std::chrono::steady_clock::now();
  while (true) {
    bool all = true;
    for (const pid_t p : pids) all = all && has_ended(p);
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (all) return elapsed_s;
    if (std::chrono::steady_clock::now() - t0 >= timeout) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// The exit code of our child `pid` (128 + signal), waited for at most `timeout`; -1 (and the
// child SIGKILLed and reaped) past that.
inline int exit_of(pid_t pid, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return -1;
}

}  // namespace testbed::process_watch
