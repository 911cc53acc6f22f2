#pragma once
// Backend `ur`'s section, `devices.arm.ur`: what the connection (hal/ur/ur_connection.h) is
// configured with, read from the scenario as is.
#include <string>

#include "scenario/checks.h"

namespace testbed::hal::ur {

namespace checks = scenario::checks;

// A Universal Robots controller (CB3 or e-Series) over RTDE, the dashboard and the script port;
// or `testbed virtual ur`. The arm's section; `devices.tool_force.backend: ur` reads the same
// controller's TCP force.
struct UrConfig {
  static constexpr const char* kName = "ur";
  std::string host;  // the robot's address (empty: not set; required)
  int rtde_port = 30004;
  int dashboard_port = 29999;
  int script_port = 30002;  // secondary interface: where the control program is sent
  double servoj_lookahead_s = 0.1;
  double servoj_gain = 300.0;
  // The control program on the robot stops the arm when the PC is silent this long.
  double robot_watchdog_s = 0.1;
  double connect_timeout_s = 2.0;
  // Power on and release the brakes from the dashboard when the arm is not RUNNING (else the
  // run stops before motion and says so).
  bool power_on = false;
  template <class V>
  void visit(V& v) {
    v.field("host", host);
    v.field("rtde_port", rtde_port, checks::int_in_range(1, 65535));
    v.field("dashboard_port", dashboard_port, checks::int_in_range(1, 65535));
    v.field("script_port", script_port, checks::int_in_range(1, 65535));
    v.field("servoj_lookahead_s", servoj_lookahead_s, checks::in_range(0.03, 0.2));
    v.field("servoj_gain", servoj_gain, checks::in_range(100.0, 2000.0));
    v.field("robot_watchdog_s", robot_watchdog_s, checks::in_range(0.004, 10.0));
    v.field("connect_timeout_s", connect_timeout_s, checks::in_range(0.05, 60.0));
    v.field("power_on", power_on);
  }
};

}  // namespace testbed::hal::ur
