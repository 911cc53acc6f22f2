#pragma once
// Backend `abb`'s section, `devices.arm.abb`: what the connection (hal/abb/abb_connection.h) is
// configured with, read from the scenario as is.
#include <string>

#include "scenario/checks.h"

namespace testbed::hal::abb {

namespace checks = scenario::checks;

// An ABB IRC5 (RobotWare 6) with an IRB120 over Robot Web Services 1.0 and EGM in joint mode,
// running the project's RAPID module (hal/abb/rapid/TestbedEGM.mod); or `testbed virtual abb`.
// The arm's section; `devices.tool_force.backend: abb` (or wrist) reads the robot's force
// sensor through EGM's measuredForce (needs the Force Control option).
struct AbbConfig {
  static constexpr const char* kName = "abb";
  std::string host;     // the controller's address (empty: not set; required)
  int rws_port = 80;    // Robot Web Services (HTTP)
  int egm_port = 6510;  // this PC's UDP port: the UdpUc device's remote port on the controller
  std::string user = "Default User";
  std::string password = "robotics";
  std::string rapid_task = "T_ROB1";
  std::string rapid_module = "TestbedEGM";
  double connect_timeout_s = 5.0;  // each RWS call, and the first EgmRobot after RAPID starts
  double egm_watchdog_s = 0.5;     // no EgmRobot this long while running: stop (exit 4)
  // The robot's side (EGMSetupUC \CommTimeout): no EgmSensor this long and RAPID stops.
  double comm_timeout_s = 1.0;
  template <class V>
  void visit(V& v) {
    v.field("host", host);
    v.field("rws_port", rws_port, checks::int_in_range(1, 65535));
    v.field("egm_port", egm_port, checks::int_in_range(1, 65535));
    v.field("user", user);
    v.field("password", password);
    v.field("rapid_task", rapid_task);
    v.field("rapid_module", rapid_module);
    v.field("connect_timeout_s", connect_timeout_s, checks::in_range(0.05, 60.0));
    v.field("egm_watchdog_s", egm_watchdog_s, checks::in_range(0.004, 60.0));
    v.field("comm_timeout_s", comm_timeout_s, checks::in_range(0.01, 60.0));
  }
};

}  // namespace testbed::hal::abb
