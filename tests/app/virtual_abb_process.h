#pragma once
// `testbed virtual abb` as a child process for end-to-end tests: the RWS port picked by the
// controller (port 0) and read back from its first line, the PC's EGM port picked here (a UDP
// port free a moment ago: the backend binds it, the controller sends to it), every wait
// bounded, and the process stopped with SIGINT (then SIGKILL) when the test ends.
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

#include "hal/net/udp.h"

extern char** environ;

namespace testbed::app_test {

class VirtualAbbProcess {
 public:
  // args: extra flags (--fault ..., --scenario ...). out: its run folder.
  VirtualAbbProcess(const std::filesystem::path& out, const std::vector<std::string>& args) {
    {
      auto probe = hal::net::UdpSocket::bind("127.0.0.1", 0);
      egm_pc = probe.local_port();
    }
    std::filesystem::create_directories(out);
    log_ = out / "virtual_stdout.txt";
    std::vector<std::string> argv = {TESTBED_BINARY,
                                     "virtual",
                                     "abb",
                                     "--rws-port",
                                     "0",
                                     "--egm-port",
                                     std::to_string(egm_pc),
                                     "--duration",
                                     "240",
                                     "--out",
                                     (out / "virtual").string()};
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
    const std::regex ports(R"(rws (\d+) egm-pc (\d+) egm-robot (\d+))");
    for (int i = 0; i < 200 && pid_ > 0; ++i) {  // up to 10 s (model load under sanitizers)
      std::smatch m;
      const std::string text = output();
      if (std::regex_search(text, m, ports)) {
        rws = std::stoi(m[1]);
        egm_robot = std::stoi(m[3]);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  ~VirtualAbbProcess() { stop(); }
  bool ready() const { return rws > 0; }

  // The --set flags that point a scenario's arm at this controller (and the force devices at
  // the robot's measuredForce; the plate, which the robot does not have, at a mock).
  std::string backend_sets() const {
    return "--set devices.arm.backend=abb --set devices.arm.abb.host=127.0.0.1 --set "
           "devices.arm.abb.rws_port=" +
           std::to_string(rws) + " --set devices.arm.abb.egm_port=" + std::to_string(egm_pc) +
           " --set devices.tool_force.backend=abb --set devices.wrist.backend=abb --set "
           "devices.plate.backend=mock";
  }

  // Stops the controller (its run folder is complete afterwards); returns its output.
  std::string stop() {
    if (pid_ > 0) {
      ::kill(pid_, SIGINT);
      int status = 0;
      for (int i = 0; i < 200; ++i) {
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

  int rws = 0, egm_pc = 0, egm_robot = 0;

 private:
  pid_t pid_ = -1;
  std::filesystem::path log_;
};

}  // namespace testbed::app_test
