#pragma once
// The scenario schema: one struct per YAML section, defaults in C++ (Drake-style).
// Each struct lists its fields once, in visit(); the YAML reader (unknown keys and wrong types
// are errors) and the resolved-scenario writer both walk that one list.
// Units and frames are in the key names: _m metres, _s seconds, _hz hertz, _rad radians,
// _N newtons; positions are in the robot base frame unless a name says otherwise.
#include <cstdint>
#include <string>
#include <vector>

#include "controllers/force/force_controller_config.h"
#include "controllers/pose_tracker_config.h"
#include "render/render_config.h"
#include "scenario/checks.h"
#include "scenario/fingerprint_program.h"
#include "sim/world_config.h"
#include "tasks/drawing_task_config.h"
#include "tasks/force_task_config.h"

namespace testbed::scenario {

// The sections that live beside the code that uses them, by their schema names.
using controllers::ControllerConfig;
using controllers::force::ForceControllerConfig;
using controllers::force::ForceModelConfig;
using controllers::force::ImpedanceConfig;
using controllers::force::LqgConfig;
using controllers::force::MpcConfig;
using controllers::force::PidConfig;
using render::RenderConfig;
using sim::SensorModelConfig;
using sim::SensorsConfig;
using sim::WorldConfig;
using sim::WorldSpringConfig;
using tasks::ForceReferenceConfig;
using tasks::ForceTaskConfig;
using tasks::ImageConfig;
using tasks::LinesConfig;
using tasks::SquareConfig;

struct PhysicsConfig {
  double timestep_s = 0.0;  // 0: the model's own <option timestep>
  template <class V>
  void visit(V& v) {
    v.field("timestep_s", timestep_s, checks::in_range(0.0, 0.01));
  }
};

struct ControlConfig {
  double rate_hz = 125.0;  // UR CB3 RTDE rate; ABB EGM runs at 250 Hz
  // The watchdog: a device silent for longer than watchdog_s stops the run (exit code 4). A PC
  // without a real-time kernel stalls for tens of milliseconds now and then (docs/safety.md,
  // "The watchdog's default"): three periods (24 ms at 125 Hz) failed real runs at random.
  double watchdog_s = 0.1;
  int watchdog_periods = 0;  // > 0: the limit is this many control periods instead of watchdog_s
  double watchdog_limit_s() const {
    return watchdog_periods > 0 ? watchdog_periods / rate_hz : watchdog_s;
  }
  template <class V>
  void visit(V& v) {
    v.field("rate_hz", rate_hz, checks::in_range(1.0, 2000.0));
    v.field("watchdog_s", watchdog_s, checks::in_range(0.001, 10.0));
    v.field("watchdog_periods", watchdog_periods, checks::int_in_range(0, 1000));
  }
};

// Backend `mock`: the device steps on demand with the loop (no physics; a sensor reads force_N).
struct MockBackendConfig {
  std::vector<double> force_N = {0.0, 0.0, 0.0};  // what a mock force sensor reads
  template <class V>
  void visit(V& v) {
    v.field("force_N", force_N, checks::size_is(3));
  }
};

// Backend `mock_rt`: the device streams on its own thread at its own rate, as a networked
// controller or sensor does, and paces the loop in real time (the arm); faults on purpose.
struct MockRtBackendConfig {
  double rate_hz = 0.0;  // 0: the control rate
  std::vector<double> force_N = {0.0, 0.0, 0.0};
  int drop_every_n = 0;         // every n-th packet is never sent (0: none)
  int delay_every_n = 0;        // every n-th packet is late (0: none) ...
  double delay_s = 0.0;         // ... by this much
  double silent_after_s = 0.0;  // the device goes quiet after this time (0: never)
  template <class V>
  void visit(V& v) {
    v.field("rate_hz", rate_hz, checks::in_range(0.0, 10000.0));
    v.field("force_N", force_N, checks::size_is(3));
    v.field("drop_every_n", drop_every_n, checks::at_least(0));
    v.field("delay_every_n", delay_every_n, checks::at_least(0));
    v.field("delay_s", delay_s, checks::in_range(0.0, 10.0));
    v.field("silent_after_s", silent_after_s, checks::in_range(0.0, 86400.0));
  }
};

// Backend `ur`: a Universal Robots controller (CB3 or e-Series) over RTDE, the dashboard and the
// script port; or `testbed virtual ur`. The arm's section; `devices.tool_force.backend: ur`
// reads the same controller's TCP force.
struct UrBackendConfig {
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

// Backend `abb`: an ABB IRC5 (RobotWare 6) with an IRB120 over Robot Web Services 1.0 and EGM
// in joint mode, running the project's RAPID module (hal/abb/rapid/TestbedEGM.mod); or `testbed
// virtual abb`. The arm's section; `devices.tool_force.backend: abb` (or wrist) reads the robot's
// force sensor through EGM's measuredForce (needs the Force Control option).
struct AbbBackendConfig {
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

// Backend `command` (fingerprint sensors): a vendor capture tool run as an external program,
// `program args... --sensor <id> --out <file.png|pgm>`, which exits 0 once it wrote the image.
struct CommandBackendConfig {
  std::string program;  // absolute, or found on PATH
  std::vector<std::string> args;
  double timeout_s = 10.0;
  template <class V>
  void visit(V& v) {
    v.field("program", program);
    v.field("args", args);
    v.field("timeout_s", timeout_s, checks::in_range(0.01, 3600.0));
  }
};

// Backend `serial` (force sensors): a sensor on a serial port (or `testbed virtual sensor`'s
// pty). arduino: seed 2's strain-gauge Arduino, polled with 't', one axis (the frame's z);
// optoforce: an OptoForce/OnRobot OMD 3-axis DAQ streaming binary frames.
struct SerialBackendConfig {
  std::string port;                  // /dev/ttyACM0, /dev/ttyUSB0, /dev/pts/7 (required)
  std::string protocol = "arduino";  // arduino | optoforce
  int baud = 0;                      // 0: the protocol's (arduino 115200, optoforce 1000000)
  double request_rate_hz = 100.0;    // arduino: 't' requests per second
  double rate_hz = 1000.0;           // optoforce: the DAQ's rate (1000, 333, 100, 30 or 10 Hz)
  double filter_hz = 150.0;          // optoforce: the DAQ's low-pass (0 none, 500, 150, 50, 15,
                                     // 5, 1.5 Hz)
  bool zero = true;                  // optoforce: tare the DAQ when the run starts
  // optoforce: counts per newton per axis, from the sensor's calibration sheet (required).
  std::vector<double> sensitivity_counts_per_N;
  double axis_sign = 1.0;  // +1 or -1: the sensor's z as mounted against the device frame's z
  double timeout_s = 0.5;  // no good frame for this long (or none at start) is a device fault
  int max_bad_frames_in_row = 10;  // that many bad frames in a row is a device fault
  template <class V>
  void visit(V& v) {
    v.field("port", port);
    v.field("protocol", protocol, checks::one_of({"arduino", "optoforce"}));
    v.field("baud", baud, checks::int_in_range(0, 4000000));
    v.field("request_rate_hz", request_rate_hz, checks::in_range(0.1, 2000.0));
    v.field("rate_hz", rate_hz, checks::in_range(10.0, 1000.0));
    v.field("filter_hz", filter_hz, checks::in_range(0.0, 500.0));
    v.field("zero", zero);
    v.field("sensitivity_counts_per_N", sensitivity_counts_per_N);
    v.field("axis_sign", axis_sign, checks::in_range(-1.0, 1.0));
    v.field("timeout_s", timeout_s, checks::in_range(0.01, 60.0));
    v.field("max_bad_frames_in_row", max_bad_frames_in_row, checks::int_in_range(1, 100000));
  }
};

// One device of the rig and the backend that serves it. Each backend has its own section
// (devices.<name>.<backend>: ...), read only when that backend is chosen; the names are those of
// hal/backends (`testbed backends` lists them with their keys).
struct DeviceConfig {
  std::string backend = "sim";
  MockBackendConfig mock;
  MockRtBackendConfig mock_rt;
  UrBackendConfig ur;
  AbbBackendConfig abb;
  CommandBackendConfig command;
  SerialBackendConfig serial;
  template <class V>
  void visit(V& v) {
    v.field("backend", backend,
            checks::one_of({"sim", "mock", "mock_rt", "ur", "abb", "command", "serial"}));
    v.field("mock", mock);
    v.field("mock_rt", mock_rt);
    v.field("ur", ur);
    v.field("abb", abb);
    v.field("command", command);
    v.field("serial", serial);
  }
};

// Devices may use different backends: a real arm with the sim's sensors is refused (the sim's
// sensors measure the sim's arm), a sim arm with a real sensor is hardware in the loop.
struct DevicesConfig {
  DeviceConfig arm;
  DeviceConfig tool_force;   // pen (UR5 cell) or probe (IRB120 cell) contact force
  DeviceConfig plate;        // IRB120 cell: the load cell under the sensor plate
  DeviceConfig wrist;        // IRB120 cell: the sensor between flange and probe
  DeviceConfig fingerprint;  // IRB120 cell: the fingerprint sensors under test (sim | command)
  template <class V>
  void visit(V& v) {
    v.field("arm", arm);
    v.field("tool_force", tool_force);
    v.field("plate", plate);
    v.field("wrist", wrist);
    v.field("fingerprint", fingerprint);
  }
};

// The tool on the flange as the robot side is told it (the belief): a spring-loaded pen (UR5
// cell) or a rubber probe (IRB120 cell). The controllers, the ink and the safety checks use
// these values; the sim's physics does not (it takes world:). In sim a belief that differs from
// the model is allowed (robustness studies) and reported; a tip further from the model's than
// the tool's travel is an error.
struct ToolConfig {
  std::vector<double> tip_offset_m = {0.0, 0.0, 0.12};  // tool0 -> tip at rest, flange frame
  double spring_stiffness_N_m = 500.0;
  double spring_preload_N = 1.0;
  double travel_m = 0.006;
  double tip_mass_kg = 0.015;
  template <class V>
  void visit(V& v) {
    v.field("tip_offset_m", tip_offset_m, checks::size_is(3));
    v.field("spring_stiffness_N_m", spring_stiffness_N_m, checks::positive());
    v.field("spring_preload_N", spring_preload_N, checks::non_negative());
    v.field("travel_m", travel_m, checks::positive());
    v.field("tip_mass_kg", tip_mass_kg, checks::non_negative());
  }
};

// The sheet being drawn on, in the robot base frame.
struct PaperConfig {
  // Defaults: the A4 sheet of models/ur5_draw.xml, 0.45 m in front of the base, long side
  // along base +y.
  std::vector<double> center_m = {0.45, 0.0, 0.002};  // centre of the top surface
  std::vector<double> size_m = {0.297, 0.210};        // along paper x, paper y (A4)
  double yaw_rad = 1.5707963267948966;                // paper x axis vs base x axis
  template <class V>
  void visit(V& v) {
    v.field("center_m", center_m, checks::size_is(3));
    v.field("size_m", size_m, checks::all_positive(2));
    v.field("yaw_rad", yaw_rad, checks::in_range(-7.0, 7.0));
  }
};

struct TaskConfig {
  // draw_square | parallel_lines | draw_image | hold | force_control | fingerprint_program
  std::string type = "draw_square";
  std::vector<double> home_q_rad;    // empty: the model's "home" keyframe (sim) / required on hw
  double home_speed_fraction = 0.3;  // of each joint's speed limit, for moves to/from home
  double hold_s = 1.0;               // hold: how long to hold the home pose
  SquareConfig square;
  LinesConfig lines;
  ImageConfig image;
  ForceTaskConfig force;
  FingerprintTaskConfig fingerprint;
  template <class V>
  void visit(V& v) {
    v.field("type", type,
            checks::one_of({"draw_square", "parallel_lines", "draw_image", "hold", "force_control",
                            "fingerprint_program"}));
    v.field("home_q_rad", home_q_rad);
    v.field("home_speed_fraction", home_speed_fraction, checks::in_range(0.01, 1.0));
    v.field("hold_s", hold_s, checks::non_negative());
    v.field("square", square);
    v.field("lines", lines);
    v.field("image", image);
    v.field("force", force);
    v.field("fingerprint", fingerprint);
  }
};

struct SafetyConfig {
  double max_tool_force_N = 20.0;        // contact force limit
  double max_tracking_error_m = 0.01;    // commanded vs measured tool position
  double joint_limit_margin_rad = 0.01;  // stop this close to a joint limit
  double speed_limit_fraction = 1.0;     // of the model's joint speed limits
  double singularity_tolerance = 1e-4;   // stop when |det J| falls below (seed 1: 1e-4)
  // Drawing: the pen must first touch the paper with its tip (at rest) within this of the
  // paper's height, and must touch at every pen-down; otherwise a safety stop (exit code 3).
  double contact_height_tolerance_m = 0.003;
  // The allowed joint window (rad); empty: the robot's joint limits.
  std::vector<double> joint_window_min_rad;
  std::vector<double> joint_window_max_rad;
  template <class V>
  void visit(V& v) {
    v.field("max_tool_force_N", max_tool_force_N, checks::positive());
    v.field("max_tracking_error_m", max_tracking_error_m, checks::positive());
    v.field("joint_limit_margin_rad", joint_limit_margin_rad, checks::in_range(0.0, 1.0));
    v.field("speed_limit_fraction", speed_limit_fraction, checks::in_range(0.01, 1.0));
    v.field("singularity_tolerance", singularity_tolerance, checks::in_range(0.0, 1.0));
    v.field("contact_height_tolerance_m", contact_height_tolerance_m, checks::in_range(1e-5, 0.1));
    v.field("joint_window_min_rad", joint_window_min_rad);
    v.field("joint_window_max_rad", joint_window_max_rad);
  }
};

struct OutputsConfig {
  std::string dir;  // empty: renders/<scenario name>
  int log_every_n_cycles = 1;
  RenderConfig render;
  template <class V>
  void visit(V& v) {
    v.field("dir", dir);
    v.field("log_every_n_cycles", log_every_n_cycles, checks::at_least(1));
    v.field("render", render);
  }
};

struct Scenario {
  std::string name = "unnamed";
  std::string cell = "ur5_draw";  // ur5_draw | irb120_fingerprint
  std::string model;              // empty: models/<cell>.xml
  int64_t seed = 0;
  double duration_s = 120.0;  // hard cap on the run
  PhysicsConfig physics;
  ControlConfig control;
  DevicesConfig devices;
  ToolConfig tool;
  PaperConfig paper;
  TaskConfig task;
  ControllerConfig controller;
  ForceControllerConfig force_controller;
  WorldConfig world;
  SafetyConfig safety;
  OutputsConfig outputs;

  template <class V>
  void visit(V& v) {
    v.field("name", name);
    v.field("cell", cell, checks::one_of({"ur5_draw", "irb120_fingerprint"}));
    v.field("model", model);
    v.field("seed", seed);
    v.field("duration_s", duration_s, checks::in_range(0.001, 86400.0));
    v.field("physics", physics);
    v.field("control", control);
    v.field("devices", devices);
    v.field("tool", tool);
    v.field("paper", paper);
    v.field("task", task);
    v.field("controller", controller);
    v.field("force_controller", force_controller);
    v.field("world", world);
    v.field("safety", safety);
    v.field("outputs", outputs);
  }
};

}  // namespace testbed::scenario
