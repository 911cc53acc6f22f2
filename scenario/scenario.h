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
#include "scenario/devices_config.h"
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
  // The loop's period: what the backends, the sim and the controllers are given (each derives
  // what its protocol needs from it).
  double period_s() const { return 1.0 / rate_hz; }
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
