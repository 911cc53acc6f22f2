#pragma once
// `testbed virtual sensor` as a child process for end-to-end tests: its pty's path read back
// from its first line ("serial /dev/pts/N"), every wait bounded, and the process stopped with
// SIGINT (then SIGKILL) when the test ends.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace testbed::app_test {

class VirtualSensorProcess {
 public:
  // args: --protocol ..., --constant ..., --fault ...; out: where its output goes.
  VirtualSensorProcess(const std::filesystem::path& out, const std::vector<std::string>& args) {
    std::filesystem::create_directories(out);
    log_ = out / "virtual_sensor_stdout.txt";
    std::vector<std::string> argv = {TESTBED_BINARY, "virtual", "sensor", "--duration", "240"};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> c;
    for (auto& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    if (posix_spawn(&pid_, TESTBED_BINARY, &actions, nullptr, c.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    const std::regex first_line(R"(serial (/dev/\S+))");
    for (int i = 0; i < 200 && pid_ > 0; ++i) {  // up to 10 s
      std::smatch m;
      const std::string text = output();
      if (std::regex_search(text, m, first_line)) {
        port = m[1];
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  ~VirtualSensorProcess() { stop(); }
  bool ready() const { return !port.empty(); }

  std::string stop() {
    if (pid_ > 0) {
      ::kill(pid_, SIGINT);
      int status = 0;
      for (int i = 0; i < 100; ++i) {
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

  std::string port;

 private:
  pid_t pid_ = -1;
  std::filesystem::path log_;
};

}  // namespace testbed::app_test
