#pragma once
// `testbed virtual ur` as a child process for end-to-end tests: free ports picked by the
// controller (port 0) and read back from its first line, every wait bounded, and the process
// stopped with SIGINT (then SIGKILL) when the test ends.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/app/child_process.h"

namespace testbed::app_test {

class VirtualUrProcess {
 public:
  // args: extra flags (--version cb3, --fault ...). out: its run folder.
  VirtualUrProcess(const std::filesystem::path& out, const std::vector<std::string>& args) {
    std::filesystem::create_directories(out);
    log_ = out / "virtual_stdout.txt";
    std::vector<std::string> argv = {TESTBED_BINARY,
                                     "virtual",
                                     "ur",
                                     "--rtde-port",
                                     "0",
                                     "--dashboard-port",
                                     "0",
                                     "--primary-port",
                                     "0",
                                     "--secondary-port",
                                     "0",
                                     "--duration",
                                     "240",
                                     "--out",
                                     (out / "virtual").string()};
    argv.insert(argv.end(), args.begin(), args.end());
    child_.start(argv, log_);
    const std::regex ports(R"(rtde (\d+) dashboard (\d+) primary (\d+) secondary (\d+))");
    if (const auto m = child_.wait_for(ports)) {  // up to 10 s (model load under sanitizers)
      rtde = std::stoi((*m)[1]);
      dashboard = std::stoi((*m)[2]);
      primary = std::stoi((*m)[3]);
      secondary = std::stoi((*m)[4]);
    }
  }
  ~VirtualUrProcess() { stop(); }
  bool ready() const { return rtde > 0; }

  // The --set flags that point a scenario's arm at this controller.
  std::string backend_sets() const {
    return "--set devices.arm.backend=ur --set devices.arm.ur.host=127.0.0.1 --set "
           "devices.arm.ur.rtde_port=" +
           std::to_string(rtde) +
           " --set devices.arm.ur.dashboard_port=" + std::to_string(dashboard) +
           " --set devices.arm.ur.script_port=" + std::to_string(secondary);
  }

  // Stops the controller (its run folder is complete afterwards); returns its output.
  std::string stop() { return child_.stop(); }
  std::string output() const { return child_.output(); }

  int rtde = 0, dashboard = 0, primary = 0, secondary = 0;

 private:
  ChildProcess child_;
  std::filesystem::path log_;
};

}  // namespace testbed::app_test
