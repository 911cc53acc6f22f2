#pragma once
// The console tests' scenario: a hold of the UR5 on mock devices. The arm streams in real time
// (mock_rt), so the run lasts as long as it is told and can be stopped; the pen's force sensor
// reads a constant 1.5 N.
#include <string>

namespace testbed::console_test {

// `mock_rt`: the arm's streaming settings (faults), e.g. "delay_every_n: 25, delay_s: 0.04".
inline std::string hold_yaml(const std::string& name, double hold_s, double duration_s = 60,
                             const std::string& mock_rt = "") {
  return "name: " + name + "\ncell: ur5_draw\nduration_s: " + std::to_string(duration_s) +
         "\ntask: {type: hold, hold_s: " + std::to_string(hold_s) +
         "}\ndevices:\n  arm: {backend: mock_rt, mock_rt: {" + mock_rt +
         "}}\n"
         "  tool_force: {backend: mock, mock: {force_N: [0, 0, 1.5]}}\n"
         "outputs: {render: {enabled: false}}\n";
}

}  // namespace testbed::console_test
