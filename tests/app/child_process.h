#pragma once
// A `testbed` child process for end-to-end tests (the virtual UR, ABB and sensor peers): its
// stdout and stderr to a file, its output polled for a line with every wait bounded, and stopped
// with SIGINT (the peer's own clean shutdown: its run folder complete), then SIGKILL.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace testbed::app_test {

class ChildProcess {
 public:
  ChildProcess() = default;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() { stop(); }

  // argv[0] is the program; its output (both streams) goes to `log`.
  void start(std::vector<std::string> argv, const std::filesystem::path& log) {
    log_ = log;
    std::vector<char*> c;
    for (auto& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    if (posix_spawn(&pid_, c[0], &actions, nullptr, c.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }

  // The submatches of `pattern` once the output has it, polled every 50 ms at most `tries`
  // times; nothing when it never came (or the process did not start).
  std::optional<std::vector<std::string>> wait_for(const std::regex& pattern, int tries = 200) {
    for (int i = 0; i < tries && pid_ > 0; ++i) {
      std::smatch m;
      const std::string text = output();
      if (std::regex_search(text, m, pattern)) return std::vector<std::string>(m.begin(), m.end());
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return std::nullopt;
  }

  // SIGINT, up to `tries` x 50 ms for it to exit, then SIGKILL; returns the output.
  std::string stop(int tries = 200) {
    if (pid_ > 0) {
      ::kill(pid_, SIGINT);
      int status = 0;
      for (int i = 0; i < tries; ++i) {
        if (::waitpid(pid_, &status, WNOHANG) == pid_) {
          pid_ = -1;
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      if (pid_ > 0) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        pid_ = -1;
      }
    }
    return output();
  }

  std::string output() const {
    std::ifstream in(log_);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

 private:
  pid_t pid_ = -1;
  std::filesystem::path log_;
};

}  // namespace testbed::app_test
