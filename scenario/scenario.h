#pragma once
// The scenario schema: one struct per YAML section, defaults in C++ (Drake-style).
// Each struct lists its fields once, in visit(); the YAML reader (unknown keys and wrong types
// are errors) and the resolved-scenario writer both walk that one list.
// Units and frames are in the key names: _m metres, _s seconds, _hz hertz, _rad radians,
// _N newtons; positions are in the robot base frame unless a name says otherwise.
#include <cstdint>
#include <string>
#include <vector>

#include "hal/replay/replay_config.h"
#include "scenario/checks.h"
#include "scenario/fingerprint_program.h"

namespace testbed::scenario {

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
  hal::replay::ReplayBackendConfig replay;
  template <class V>
  void visit(V& v) {
    v.field("backend", backend,
            checks::one_of({"sim", "mock", "mock_rt", "ur", "abb", "command", "serial", "replay"}));
    v.field("mock", mock);
    v.field("mock_rt", mock_rt);
    v.field("ur", ur);
    v.field("abb", abb);
    v.field("command", command);
    v.field("serial", serial);
    v.field("replay", replay);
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

// One force sensor's measurement chain (sensing/sensor_model.h), simulated by the sim backend on
// top of the true force: bias, white noise, the Arduino's ADC, moving average, transport delay.
struct SensorModelConfig {
  double sample_rate_hz = 0.0;  // 0: once per control cycle; at most the physics rate
  double gain = 1.0;  // true sensitivity / the one its calibration assumes (a miscalibration)
  double bias_N = 0.0;
  double noise_variance_N2 = 0.0;  // the thesis simulates 0.01 N^2
  bool arduino_adc = false;        // the 10-bit ADC and calibration of thesis 3.5.2
  int moving_average_window = 1;   // sensor samples; 1 = no filter
  int delay_samples = 0;           // sensor samples of transport delay
  template <class V>
  void visit(V& v) {
    v.field("sample_rate_hz", sample_rate_hz, checks::in_range(0.0, 1e6));
    v.field("gain", gain, checks::in_range(0.1, 10.0));
    v.field("bias_N", bias_N, checks::in_range(-1e3, 1e3));
    v.field("noise_variance_N2", noise_variance_N2, checks::in_range(0.0, 100.0));
    v.field("arduino_adc", arduino_adc);
    v.field("moving_average_window", moving_average_window, checks::at_least(1));
    v.field("delay_samples", delay_samples, checks::at_least(0));
  }
};

// The force sensors of the IRB120 cell: the load cell under the sensor plate and a 3-axis
// sensor between the flange and the probe (force in the tool frame).
struct SensorsConfig {
  SensorModelConfig plate;
  SensorModelConfig wrist;
  template <class V>
  void visit(V& v) {
    v.field("plate", plate);
    v.field("wrist", wrist);
  }
};

// A compliant joint of the simulated world; 0 keeps the model's value.
struct WorldSpringConfig {
  double stiffness_N_m = 0.0;
  double damping_N_s_m = 0.0;
  template <class V>
  void visit(V& v) {
    v.field("stiffness_N_m", stiffness_N_m, checks::in_range(0.0, 1e7));
    v.field("damping_N_s_m", damping_N_s_m, checks::in_range(0.0, 1e4));
  }
};

// What the simulated world is (sim only: an error with a real backend, whose world is real).
// The physics uses these; the robot side is told tool: and never sees them.
struct WorldConfig {
  // The tool's spring in the model: the pen's (UR5 cell, model: 500 N/m, 1 N preload kept) or
  // the rubber probe's (IRB120 cell, model: 2000 N/m, 5 N s/m).
  WorldSpringConfig tool;
  // IRB120 cell: the load cell's spring (model: 20000 N/m); changing it keeps the load cell
  // tared (its spring still carries the plate's weight).
  WorldSpringConfig plate;
  // The force sensors' measurement chains, simulated on top of the true force.
  SensorsConfig sensors;
  template <class V>
  void visit(V& v) {
    v.field("tool", tool);
    v.field("plate", plate);
    v.field("sensors", sensors);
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

struct SquareConfig {
  std::vector<double> center_on_paper_m = {0.0, 0.0};  // paper frame, from the paper centre
  double side_m = 0.05;
  double draw_speed_m_s = 0.02;
  double travel_speed_m_s = 0.05;
  double lift_m = 0.01;          // pen-up height above the paper
  double compression_m = 0.002;  // pen compression while drawing
  template <class V>
  void visit(V& v) {
    v.field("center_on_paper_m", center_on_paper_m, checks::size_is(2));
    v.field("side_m", side_m, checks::in_range(0.001, 0.2));
    v.field("draw_speed_m_s", draw_speed_m_s, checks::in_range(1e-4, 0.5));
    v.field("travel_speed_m_s", travel_speed_m_s, checks::in_range(1e-4, 0.5));
    v.field("lift_m", lift_m, checks::in_range(0.001, 0.2));
    v.field("compression_m", compression_m, checks::non_negative());
  }
};

// Seed 1's task: two parallel lines from a taught start point and end point.
struct LinesConfig {
  // Taught points on the paper (paper frame, m): line 1 starts at the start point, line 2 ends
  // at the end point.
  std::vector<double> start_on_paper_m = {-0.06, -0.04};
  std::vector<double> end_on_paper_m = {0.06, 0.04};
  // Or as a teach pendant records them: joint configurations whose pen tip (projected onto the
  // paper) is the point. When given they replace the points above.
  std::vector<double> start_q_rad;
  std::vector<double> end_q_rad;
  // On hardware: freedrive teach mode, the user moves the arm and presses Enter (twice).
  bool teach_in_freedrive = false;
  double length_m = 0.05;
  double spacing_m = 0.10;
  double draw_speed_m_s = 0.02;
  double travel_speed_m_s = 0.05;
  double lift_m = 0.02;          // lift-off points this far above the line ends
  double compression_m = 0.002;  // pen compression while drawing
  template <class V>
  void visit(V& v) {
    v.field("start_on_paper_m", start_on_paper_m, checks::size_is(2));
    v.field("end_on_paper_m", end_on_paper_m, checks::size_is(2));
    v.field("start_q_rad", start_q_rad);
    v.field("end_q_rad", end_q_rad);
    v.field("teach_in_freedrive", teach_in_freedrive);
    v.field("length_m", length_m, checks::in_range(0.001, 0.3));
    v.field("spacing_m", spacing_m, checks::in_range(0.001, 0.3));
    v.field("draw_speed_m_s", draw_speed_m_s, checks::in_range(1e-4, 0.5));
    v.field("travel_speed_m_s", travel_speed_m_s, checks::in_range(1e-4, 0.5));
    v.field("lift_m", lift_m, checks::in_range(0.001, 0.2));
    v.field("compression_m", compression_m, checks::non_negative());
  }
};

// Seed 1's extra task (section 6): draw a black-and-white image. Lengths are on the paper.
struct ImageConfig {
  std::string path;       // PNG, JPEG or BMP; absolute, or relative to the scenario file
  double width_m = 0.15;  // the image's width on the paper; its height follows the aspect
  std::vector<double> center_on_paper_m = {0.0, 0.0};  // paper frame, from the sheet's centre
  int threshold = -1;               // grey level below which a pixel is ink; -1: Otsu's threshold
  bool invert = false;              // light lines on a dark ground
  double min_speck_area_mm2 = 0.5;  // ink blobs smaller than this are dirt, not lines
  double max_megapixels = 40.0;     // a larger image (by its header) is refused before decoding
  std::string thinning = "zhang_suen";  // zhang_suen | guo_hall
  double spur_length_mm = 2.0;          // skeleton branches shorter than this into a free end go
  double simplify_tolerance_mm = 0.05;  // Douglas-Peucker on the strokes
  double join_cutoff_mm = 1.5;          // closer strokes may be joined pen-down, if the join is ink
  double max_join_turn_deg = 45.0;      // a line goes on through a junction when it turns less
  double corner_angle_deg = 20.0;       // the pen stops at corners sharper than this
  double tour_time_limit_s = 5.0;       // safety net for the tour search (it converges first)
  double draw_speed_m_s = 0.03;
  double travel_speed_m_s = 0.10;
  double max_acceleration_m_s2 = 1.0;  // of the tool, within the UR5's
  double lift_m = 0.005;               // pen-up height above the paper
  double compression_m = 0.002;        // pen compression while drawing
  template <class V>
  void visit(V& v) {
    v.field("path", path);
    v.field("width_m", width_m, checks::in_range(0.005, 0.5));
    v.field("center_on_paper_m", center_on_paper_m, checks::size_is(2));
    v.field("threshold", threshold, checks::int_in_range(-1, 255));
    v.field("invert", invert);
    v.field("min_speck_area_mm2", min_speck_area_mm2, checks::non_negative());
    v.field("max_megapixels", max_megapixels, checks::in_range(0.01, 400.0));
    v.field("thinning", thinning, checks::one_of({"zhang_suen", "guo_hall"}));
    v.field("spur_length_mm", spur_length_mm, checks::non_negative());
    v.field("simplify_tolerance_mm", simplify_tolerance_mm, checks::in_range(0.0, 5.0));
    v.field("join_cutoff_mm", join_cutoff_mm, checks::non_negative());
    v.field("max_join_turn_deg", max_join_turn_deg, checks::in_range(0.0, 90.0));
    v.field("corner_angle_deg", corner_angle_deg, checks::in_range(0.0, 180.0));
    v.field("tour_time_limit_s", tour_time_limit_s, checks::in_range(0.0, 600.0));
    v.field("draw_speed_m_s", draw_speed_m_s, checks::in_range(1e-4, 0.5));
    v.field("travel_speed_m_s", travel_speed_m_s, checks::in_range(1e-4, 0.5));
    v.field("max_acceleration_m_s2", max_acceleration_m_s2, checks::in_range(0.01, 15.0));
    v.field("lift_m", lift_m, checks::in_range(0.001, 0.2));
    v.field("compression_m", compression_m, checks::non_negative());
  }
};

// The force reference of a force-control experiment, from the start of force control.
struct ForceReferenceConfig {
  // step: low_N, then high_N from step_time_s on. square: low_N, then high_N and low_N for
  // period_s / 2 each. random_steps: the thesis's identification signal, toggling between the
  // two levels with holds uniform in [min_hold_s, max_hold_s] (seeded by the scenario seed).
  std::string type = "step";  // step | square | random_steps
  double low_N = 0.0;
  double high_N = 5.0;
  double step_time_s = 0.0;
  double period_s = 10.0;  // square: 0.1 Hz (thesis figure 3.3)
  double min_hold_s = 0.1;
  double max_hold_s = 1.0;
  template <class V>
  void visit(V& v) {
    v.field("type", type, checks::one_of({"step", "square", "random_steps"}));
    v.field("low_N", low_N, checks::in_range(0.0, 1e3));
    v.field("high_N", high_N, checks::in_range(0.0, 1e3));
    v.field("step_time_s", step_time_s, checks::non_negative());
    v.field("period_s", period_s, checks::in_range(1e-3, 1e5));
    v.field("min_hold_s", min_hold_s, checks::in_range(1e-3, 1e5));
    v.field("max_hold_s", max_hold_s, checks::in_range(1e-3, 1e5));
  }
};

// Seed 2's task: approach the surface along the tool axis, then press with a commanded force.
struct ForceTaskConfig {
  std::string sensor = "plate";  // plate | wrist: the sensor that closes the loop
  // The plant: the MuJoCo cell through the HAL, or the linear model force_controller.plant
  // (as the thesis simulated).
  std::string plant = "cell";        // cell | linear_model
  double tare_s = 0.2;               // offset removal: mean reading, still, before the approach
  double approach_speed_m_s = 0.01;  // "searching for the surface" along the tool axis
  double approach_max_travel_m = 0.05;
  double contact_threshold_N = 0.5;  // contact when the tared force passes this
  double control_s = 3.0;            // force control, from contact
  double retract_m = 0.02;           // then back along the tool axis
  double retract_speed_m_s = 0.02;
  ForceReferenceConfig reference;
  template <class V>
  void visit(V& v) {
    v.field("sensor", sensor, checks::one_of({"plate", "wrist"}));
    v.field("plant", plant, checks::one_of({"cell", "linear_model"}));
    v.field("tare_s", tare_s, checks::in_range(0.0, 60.0));
    v.field("approach_speed_m_s", approach_speed_m_s, checks::in_range(1e-4, 0.1));
    v.field("approach_max_travel_m", approach_max_travel_m, checks::in_range(1e-4, 0.5));
    v.field("contact_threshold_N", contact_threshold_N, checks::in_range(1e-3, 100.0));
    v.field("control_s", control_s, checks::in_range(0.0, 86400.0));
    v.field("retract_m", retract_m, checks::in_range(0.0, 0.5));
    v.field("retract_speed_m_s", retract_speed_m_s, checks::in_range(1e-4, 0.5));
    v.field("reference", reference);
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

// The tool-pose controller (seed 1, section 4) and its gains.
struct ControllerConfig {
  std::string type =
      "differential_ik";            // differential_ik | ik | resolved_rate | jacobian_transpose
  double position_gain_1_s = 20.0;  // differential_ik, resolved_rate: K on the position error
  double rotation_gain_1_s = 20.0;  // differential_ik, resolved_rate: K on the rotation error
  double damping_m = 1e-3;          // differential_ik: damped least squares
  // jacobian_transpose: K_p in qd = K J^T xi, rad / (s m^2) on the position error (the rotation
  // error uses rotation_gain_1_s); and whether to add the path velocity feed-forward (the seed's
  // controller has none).
  double jacobian_transpose_gain = 100.0;
  bool jacobian_transpose_feed_forward = false;
  template <class V>
  void visit(V& v) {
    v.field("type", type,
            checks::one_of({"differential_ik", "ik", "resolved_rate", "jacobian_transpose"}));
    v.field("position_gain_1_s", position_gain_1_s, checks::in_range(0.0, 1000.0));
    v.field("rotation_gain_1_s", rotation_gain_1_s, checks::in_range(0.0, 1000.0));
    v.field("damping_m", damping_m, checks::in_range(0.0, 1.0));
    v.field("jacobian_transpose_gain", jacobian_transpose_gain, checks::in_range(0.0, 1e5));
    v.field("jacobian_transpose_feed_forward", jacobian_transpose_feed_forward);
  }
};

// Force controllers (seed 2, chapter 3): gains in SI units of the loop force (N) -> velocity
// along the tool axis (m/s).
struct PidConfig {
  // custom: the gains below. thesis_simulation: P 1, I 0.1, D 0.05, N 106; thesis_real_robot:
  // P 0.4, I 0.15, D 1, N 1 (thesis 3.1.3, in the units of its identified model).
  std::string preset = "custom";
  double p = 0.004;                      // (m/s)/N
  double i = 0.0;                        // (m/s)/(N s)
  double d = 0.0;                        // m/N
  double n_rad_s = 0.0;                  // derivative filter pole; 0: no D term
  std::string anti_windup = "clamping";  // none | clamping | back_calculation
  std::string filter = "forward_euler";  // forward_euler | backward_euler
  template <class V>
  void visit(V& v) {
    v.field("preset", preset, checks::one_of({"custom", "thesis_simulation", "thesis_real_robot"}));
    v.field("p", p, checks::in_range(0.0, 1e3));
    v.field("i", i, checks::in_range(0.0, 1e3));
    v.field("d", d, checks::in_range(0.0, 1e3));
    v.field("n_rad_s", n_rad_s, checks::in_range(0.0, 1e7));
    v.field("anti_windup", anti_windup, checks::one_of({"none", "clamping", "back_calculation"}));
    v.field("filter", filter, checks::one_of({"forward_euler", "backward_euler"}));
  }
};

struct ImpedanceConfig {
  double omega_rad_s = 10.0;  // closed-loop poles at -omega (zeta 1); thesis: 5
  double zeta = 1.0;
  double forgetting_factor = 0.999;
  double initial_stiffness_N_m = 5000.0;  // RLS start (an overestimate only slows the start)
  double initial_damping_N_s_m = 10.0;
  double min_contact_force_N = 0.2;  // RLS runs above this force
  template <class V>
  void visit(V& v) {
    v.field("omega_rad_s", omega_rad_s, checks::in_range(1e-3, 1e4));
    v.field("zeta", zeta, checks::in_range(0.1, 10.0));
    v.field("forgetting_factor", forgetting_factor, checks::in_range(0.5, 1.0));
    v.field("initial_stiffness_N_m", initial_stiffness_N_m, checks::in_range(1.0, 1e7));
    v.field("initial_damping_N_s_m", initial_damping_N_s_m, checks::in_range(0.0, 1e5));
    v.field("min_contact_force_N", min_contact_force_N, checks::non_negative());
  }
};

// A linear model of the loop, velocity reference (m/s) -> force (N): what LQG and MPC are
// designed on (each its own: they need different servo lags and delays to do their best), and
// the plant of `task.force.plant: linear_model`.
struct ForceModelConfig {
  // contact_servo: first-order velocity servo on a spring-damper contact, with input delay.
  // arx: A(q) y = B(q) u, a = [a1..an], b = [b1..bm] (b0 = 0), at the control rate.
  std::string type = "contact_servo";  // contact_servo | arx
  double stiffness_N_m = 1818.0;       // probe 2000 in series with plate 20000
  double damping_N_s_m = 4.5;
  double servo_time_constant_s = 0.0;
  int delay_samples = 1;
  std::vector<double> a;
  std::vector<double> b;
  template <class V>
  void visit(V& v) {
    v.field("type", type, checks::one_of({"contact_servo", "arx"}));
    v.field("stiffness_N_m", stiffness_N_m, checks::in_range(1e-3, 1e8));
    v.field("damping_N_s_m", damping_N_s_m, checks::in_range(0.0, 1e6));
    v.field("servo_time_constant_s", servo_time_constant_s, checks::in_range(0.0, 10.0));
    v.field("delay_samples", delay_samples, checks::at_least(0));
    v.field("a", a);
    v.field("b", b);
  }
};

struct LqgConfig {
  ForceModelConfig model;         // the design model
  double output_weight = 1.0;     // 1/N^2
  double integral_weight = 10.0;  // 1/(N s)^2
  double input_weight = 1e4;      // (s/m)^2
  double process_noise = 1e-6;    // (m/s)^2 through B
  double measurement_noise_N2 = 0.01;
  template <class V>
  void visit(V& v) {
    v.field("model", model);
    v.field("output_weight", output_weight, checks::in_range(0.0, 1e9));
    v.field("integral_weight", integral_weight, checks::in_range(0.0, 1e9));
    v.field("input_weight", input_weight, checks::in_range(1e-12, 1e12));
    v.field("process_noise", process_noise, checks::in_range(0.0, 1e3));
    v.field("measurement_noise_N2", measurement_noise_N2, checks::in_range(1e-12, 1e3));
  }
};

struct MpcConfig {
  ForceModelConfig model;       // the prediction model
  int prediction_horizon = 20;  // thesis: 20
  int control_horizon = 10;     // thesis: 10
  double output_weight = 1.0;
  double input_weight = 1.0;
  double input_rate_weight = 1e4;
  double max_acceleration_m_s2 = 1.0;
  double measurement_noise_N2 = 0.01;
  template <class V>
  void visit(V& v) {
    v.field("model", model);
    v.field("prediction_horizon", prediction_horizon, checks::at_least(1));
    v.field("control_horizon", control_horizon, checks::at_least(1));
    v.field("output_weight", output_weight, checks::in_range(0.0, 1e9));
    v.field("input_weight", input_weight, checks::in_range(0.0, 1e12));
    v.field("input_rate_weight", input_rate_weight, checks::in_range(0.0, 1e12));
    v.field("max_acceleration_m_s2", max_acceleration_m_s2, checks::in_range(1e-6, 1e3));
    v.field("measurement_noise_N2", measurement_noise_N2, checks::in_range(1e-12, 1e3));
  }
};

struct ForceControllerConfig {
  std::string type = "pid";        // pid | impedance_rls | lqg | mpc
  double max_velocity_m_s = 0.05;  // output limit along the tool axis (both directions)
  PidConfig pid;
  ImpedanceConfig impedance;
  LqgConfig lqg;
  MpcConfig mpc;

  ForceModelConfig plant;  // plant of task.force.plant: linear_model
  template <class V>
  void visit(V& v) {
    v.field("type", type, checks::one_of({"pid", "impedance_rls", "lqg", "mpc"}));
    // Up to 100: a linear_model plant's input is in its identification's units (the thesis's
    // model is not in m/s); on the cell the joint speed limits bound the motion anyway.
    v.field("max_velocity_m_s", max_velocity_m_s, checks::in_range(1e-5, 100.0));
    v.field("pid", pid);
    v.field("impedance", impedance);
    v.field("lqg", lqg);
    v.field("mpc", mpc);
    v.field("plant", plant);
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

struct RenderConfig {
  bool enabled = true;
  double fps = 30.0;
  int width_px = 640;
  int height_px = 480;
  std::vector<std::string> cameras = {"overview", "tool_closeup"};
  bool png_frames = true;
  double png_fps = 5.0;  // PNG stills for reports; the MP4 has every frame
  // Speed against looks (the defaults are the models' look): llvmpipe draws the shadow map at
  // shadow_size_px squared per light every frame, and msaa_samples multiplies the pixels.
  bool shadows = true;
  bool reflections = true;
  int shadow_size_px = 0;  // 0: the model's <quality shadowsize> (4096 in both cells)
  int msaa_samples = 4;    // MuJoCo's default offscreen multisampling
  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled);
    v.field("fps", fps, checks::in_range(1.0, 240.0));
    v.field("width_px", width_px, checks::at_least(16));
    v.field("height_px", height_px, checks::at_least(16));
    v.field("cameras", cameras);
    v.field("png_frames", png_frames);
    v.field("png_fps", png_fps, checks::in_range(0.01, 240.0));
    v.field("shadows", shadows);
    v.field("reflections", reflections);
    v.field("shadow_size_px", shadow_size_px, checks::int_in_range(0, 16384));
    v.field("msaa_samples", msaa_samples, checks::int_in_range(0, 16));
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
