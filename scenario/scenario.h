#pragma once
// The scenario schema: one struct per YAML section, defaults in C++ (Drake-style).
// Each struct lists its fields once, in visit(); the YAML reader (unknown keys and wrong types
// are errors) and the resolved-scenario writer both walk that one list.
// Units and frames are in the key names: _m metres, _s seconds, _hz hertz, _rad radians,
// _N newtons; positions are in the robot base frame unless a name says otherwise.
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/checks.h"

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
  template <class V>
  void visit(V& v) {
    v.field("rate_hz", rate_hz, checks::in_range(1.0, 2000.0));
  }
};

struct DeviceConfig {
  std::string backend = "sim";  // sim | mock (real backends: later)
  template <class V>
  void visit(V& v) {
    v.field("backend", backend, checks::one_of({"sim", "mock"}));
  }
};

struct DevicesConfig {
  DeviceConfig arm;
  DeviceConfig tool_force;  // pen (UR5 cell) or probe (IRB120 cell) contact force
  template <class V>
  void visit(V& v) {
    v.field("arm", arm);
    v.field("tool_force", tool_force);
  }
};

// The tool on the flange: a spring-loaded pen (UR5 cell) or a rubber probe (IRB120 cell).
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

struct TaskConfig {
  std::string type = "draw_square";  // draw_square | parallel_lines | hold
  std::vector<double> home_q_rad;    // empty: the model's "home" keyframe (sim) / required on hw
  double home_speed_fraction = 0.3;  // of each joint's speed limit, for moves to/from home
  double hold_s = 1.0;               // hold: how long to hold the home pose
  SquareConfig square;
  LinesConfig lines;
  template <class V>
  void visit(V& v) {
    v.field("type", type, checks::one_of({"draw_square", "parallel_lines", "hold"}));
    v.field("home_q_rad", home_q_rad);
    v.field("home_speed_fraction", home_speed_fraction, checks::in_range(0.01, 1.0));
    v.field("hold_s", hold_s, checks::non_negative());
    v.field("square", square);
    v.field("lines", lines);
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

struct SafetyConfig {
  double max_tool_force_N = 20.0;        // contact force limit
  double max_tracking_error_m = 0.01;    // commanded vs measured tool position
  double joint_limit_margin_rad = 0.01;  // stop this close to a joint limit
  double speed_limit_fraction = 1.0;     // of the model's joint speed limits
  double singularity_tolerance = 1e-4;   // stop when |det J| falls below (seed 1: 1e-4)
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
  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled);
    v.field("fps", fps, checks::in_range(1.0, 240.0));
    v.field("width_px", width_px, checks::at_least(16));
    v.field("height_px", height_px, checks::at_least(16));
    v.field("cameras", cameras);
    v.field("png_frames", png_frames);
    v.field("png_fps", png_fps, checks::in_range(0.01, 240.0));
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
    v.field("safety", safety);
    v.field("outputs", outputs);
  }
};

}  // namespace testbed::scenario
