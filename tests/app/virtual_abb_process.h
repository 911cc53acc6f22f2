#pragma once
// `testbed virtual abb` as a child process for end-to-end tests: the RWS port picked by the
// controller (port 0) and read back from its first line, the PC's EGM port picked here (a UDP
// port free a moment ago: the backend binds it, the controller sends to it), every wait
// bounded, and the process stopped with SIGINT (then SIGKILL) when the test ends.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/app/child_process.h"

#include "net/udp.h"

namespace testbed::app_test {

class VirtualAbbProcess {
 public:
  // args: extra flags (--fault ..., --scenario ...). out: its run folder.
  VirtualAbbProcess(const std::filesystem::path& out, const std::vector<std::string>& args) {
    {
      auto probe = net::UdpSocket::bind("127.0.0.1", 0);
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
    child_.start(argv, log_);
    const std::regex ports(R"(rws (\d+) egm-pc (\d+) egm-robot (\d+))");
    if (const auto m = child_.wait_for(ports)) {  // up to 10 s (model load under sanitizers)
      rws = std::stoi((*m)[1]);
      egm_robot = std::stoi((*m)[3]);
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
  std::string stop() { return child_.stop(); }
  std::string output() const { return child_.output(); }

  int rws = 0, egm_pc = 0, egm_robot = 0;

 private:
  ChildProcess child_;
  std::filesystem::path log_;
};

}  // namespace testbed::app_test
