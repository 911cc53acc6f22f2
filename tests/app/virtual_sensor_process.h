#pragma once
// `testbed virtual sensor` as a child process for end-to-end tests: its pty's path read back
// from its first line ("serial /dev/pts/N"), every wait bounded, and the process stopped with
// SIGINT (then SIGKILL) when the test ends.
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

class VirtualSensorProcess {
 public:
  // args: --protocol ..., --constant ..., --fault ...; out: where its output goes.
  VirtualSensorProcess(const std::filesystem::path& out, const std::vector<std::string>& args) {
    std::filesystem::create_directories(out);
    log_ = out / "virtual_sensor_stdout.txt";
    std::vector<std::string> argv = {TESTBED_BINARY, "virtual", "sensor", "--duration", "240"};
    argv.insert(argv.end(), args.begin(), args.end());
    child_.start(argv, log_);
    const std::regex first_line(R"(serial (/dev/\S+))");
    if (const auto m = child_.wait_for(first_line)) port = (*m)[1];  // up to 10 s
  }
  ~VirtualSensorProcess() { stop(); }
  bool ready() const { return !port.empty(); }

  std::string stop() { return child_.stop(100); }
  std::string output() const { return child_.output(); }

  std::string port;

 private:
  ChildProcess child_;
  std::filesystem::path log_;
};

}  // namespace testbed::app_test
