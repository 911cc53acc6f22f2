#pragma once
// The fingerprint test programs of seed 2 (thesis 4.2) as scenario steps, and the bench they run
// on. A program is a list of steps, each a one-key map (or the key alone for a step with its
// defaults):
//   move_to: <sensor>            joint move to approach_height_m above the sensor's window, the
//                                probe along its normal (or {sensor, tilt_x_rad, tilt_y_rad,
//                                yaw_rad}: the probe tilted about the window's axes, turned
//                                about its normal)
//   approach                     tare the loop sensor, then along the tool axis until contact
//   press: {force_N, hold_s | until: capture}   force control at force_N (0: task.fingerprint
//                                .force_N, the GUI's text box); hold for hold_s, or until the
//                                sensor has taken a picture
//   offset: {dx_m, dy_m, dz_m, rx_rad, ry_rad, rz_rad, speed_m_s, rotation_speed_rad_s}
//                                while pressing: move the contact over the window (dx, dy in
//                                the window's frame; dz is along the normal and must be 0: the
//                                force sets it) and turn the probe about the tool's x, y, z axes
//                                at its tip, holding the force
//   release                      back along the tool axis to approach_height_m above the window
//   repeat: {times, steps: [...]}
//   for_each_sensor: [...]       (or {sensors: [...], steps: [...]}) the steps for each sensor of
//                                the bench in turn, each preceded by a move_to it
//   calibrate_wrist              the wrist F/T sensor's gravity compensation from a pose sequence
// Units in the key names as everywhere (force_N, hold_s: the issue's `force`, `hold`).
#include <optional>
#include <string>
#include <vector>

#include "scenario/checks.h"

namespace testbed::scenario {

// One sensor under test, as the robot side is told it (in sim: checked against the model's
// site fp_<name>).
struct BenchSensorConfig {
  std::string name;
  std::vector<double> window_center_m = {0.0, 0.0, 0.0};  // base frame, on the surface
  std::vector<double> window_size_m = {0.008, 0.008};     // along the window's x, y
  template <class V>
  void visit(V& v) {
    v.field("name", name);
    v.field("window_center_m", window_center_m, checks::size_is(3));
    v.field("window_size_m", window_size_m, checks::all_positive(2));
  }
};

struct MoveToStep {
  static constexpr const char* kShorthand = "sensor";
  std::string sensor;
  double tilt_x_rad = 0.0;  // probe tilted about the window's x axis (at the window's centre)
  double tilt_y_rad = 0.0;
  double yaw_rad = 0.0;  // probe turned about the window's normal
  template <class V>
  void visit(V& v) {
    v.field("sensor", sensor);
    v.field("tilt_x_rad", tilt_x_rad, checks::in_range(-0.6, 0.6));
    v.field("tilt_y_rad", tilt_y_rad, checks::in_range(-0.6, 0.6));
    v.field("yaw_rad", yaw_rad, checks::in_range(-3.2, 3.2));
  }
};

struct ApproachStep {
  double speed_m_s = 0.0;  // 0: task.fingerprint.approach_speed_m_s
  template <class V>
  void visit(V& v) {
    v.field("speed_m_s", speed_m_s, checks::in_range(0.0, 0.1));
  }
};

struct PressStep {
  double force_N = 0.0;  // 0: task.fingerprint.force_N
  double hold_s = 0.0;   // with until: "" (hold_s > 0 then)
  std::string until;     // "" | capture
  template <class V>
  void visit(V& v) {
    v.field("force_N", force_N, checks::in_range(0.0, 1e3));
    v.field("hold_s", hold_s, checks::in_range(0.0, 600.0));
    v.field("until", until, checks::one_of({"", "capture"}));
  }
};

struct OffsetStep {
  double dx_m = 0.0, dy_m = 0.0, dz_m = 0.0;        // window frame
  double rx_rad = 0.0, ry_rad = 0.0, rz_rad = 0.0;  // about the tool's axes at its tip
  double speed_m_s = 0.01;
  double rotation_speed_rad_s = 0.5;
  template <class V>
  void visit(V& v) {
    v.field("dx_m", dx_m, checks::in_range(-0.1, 0.1));
    v.field("dy_m", dy_m, checks::in_range(-0.1, 0.1));
    v.field("dz_m", dz_m, checks::in_range(-0.1, 0.1));
    v.field("rx_rad", rx_rad, checks::in_range(-1.0, 1.0));
    v.field("ry_rad", ry_rad, checks::in_range(-1.0, 1.0));
    v.field("rz_rad", rz_rad, checks::in_range(-3.2, 3.2));
    v.field("speed_m_s", speed_m_s, checks::in_range(1e-4, 0.1));
    v.field("rotation_speed_rad_s", rotation_speed_rad_s, checks::in_range(1e-3, 3.0));
  }
};

struct ReleaseStep {
  double speed_m_s = 0.0;  // 0: task.fingerprint.release_speed_m_s
  template <class V>
  void visit(V& v) {
    v.field("speed_m_s", speed_m_s, checks::in_range(0.0, 0.2));
  }
};

// The wrist F/T sensor's gravity compensation calibrated in the cell (thesis 2.4): the probe
// at rest in seven orientations at the transit height (pointing down, tilted by tilt_rad about
// the tool's x and y both ways, and turned and tilted twice more), hold_s each, the mean reading
// of each hold's second half; then bias, mass and centre of mass by least squares
// (sensing/gravity_compensation.h).
struct CalibrateWristStep {
  double tilt_rad = 0.5;
  double hold_s = 0.4;
  template <class V>
  void visit(V& v) {
    v.field("tilt_rad", tilt_rad, checks::in_range(0.1, 1.0));
    v.field("hold_s", hold_s, checks::in_range(0.05, 10.0));
  }
};

struct ProgramStep;

struct RepeatStep {
  int times = 1;
  std::vector<ProgramStep> steps;
  template <class V>
  void visit(V& v);
};

struct ForEachSensorStep {
  static constexpr const char* kShorthand = "steps";
  std::vector<std::string> sensors;  // empty: every sensor of the bench, in its order
  std::vector<ProgramStep> steps;
  template <class V>
  void visit(V& v);
};

// Exactly one of these is given.
struct ProgramStep {
  std::optional<MoveToStep> move_to;
  std::optional<ApproachStep> approach;
  std::optional<PressStep> press;
  std::optional<OffsetStep> offset;
  std::optional<ReleaseStep> release;
  std::optional<RepeatStep> repeat;
  std::optional<ForEachSensorStep> for_each_sensor;
  std::optional<CalibrateWristStep> calibrate_wrist;
  template <class V>
  void visit(V& v) {
    v.field("move_to", move_to);
    v.field("approach", approach);
    v.field("press", press);
    v.field("offset", offset);
    v.field("release", release);
    v.field("repeat", repeat);
    v.field("for_each_sensor", for_each_sensor);
    v.field("calibrate_wrist", calibrate_wrist);
  }
};

template <class V>
void RepeatStep::visit(V& v) {
  v.field("times", times, checks::int_in_range(1, 100000));
  v.field("steps", steps);
}

template <class V>
void ForEachSensorStep::visit(V& v) {
  v.field("sensors", sensors);
  v.field("steps", steps);
}

// The bench of models/irb120_fingerprint.xml (base frame: the world less the base at z 0.75).
inline std::vector<BenchSensorConfig> default_bench() {
  return {{"jig", {0.35, -0.03, 0.156}, {0.010, 0.010}},
          {"fpc_phone", {0.25, -0.19, 0.051}, {0.008, 0.008}},
          {"ome_phone", {0.25, 0.19, 0.051}, {0.010, 0.010}},
          {"ref_board", {0.42, 0.2, 0.089}, {0.014, 0.014}}};
}

// Seed 2's test programs (task.type: fingerprint_program).
struct FingerprintTaskConfig {
  double force_N = 5.0;             // the reference (the thesis GUI's text box); --set it
  std::string sensor = "wrist";     // the loop's force sensor: wrist (any mount) | plate (jig only)
  double approach_height_m = 0.01;  // move_to stops this far above the window
  double approach_speed_m_s = 0.02;
  double approach_max_travel_m = 0.03;  // no contact within this: a safety stop
  double contact_threshold_N = 0.3;
  // The loop sensor's offset: its mean reading over the second half of tare_s, still in the
  // air, once per stop over a sensor (after the move there).
  double tare_s = 0.2;
  double release_speed_m_s = 0.05;
  double move_speed_fraction = 0.6;  // of each joint's speed limit, for move_to
  // A capture is taken once the force has been within capture_band_percent of the reference
  // for capture_settle_s; a press that cannot settle within press_timeout_s is a safety stop.
  double capture_band_percent = 1.0;
  double capture_settle_s = 0.04;
  double press_timeout_s = 3.0;
  // With a calibrate_wrist step: the wrist reading in the loop is compensated for the probe's
  // weight at every orientation (instead of the tare at each stop).
  bool gravity_compensation = false;
  // The most steps the program may have once every repeat and for_each_sensor is expanded
  // (each expanded step is a phase held in memory: nested repeats multiply, and are counted
  // before anything is expanded).
  int max_program_steps = 1000000;
  std::vector<BenchSensorConfig> bench = default_bench();
  std::vector<ProgramStep> program;
  template <class V>
  void visit(V& v) {
    v.field("force_N", force_N, checks::in_range(0.01, 1e3));
    v.field("sensor", sensor, checks::one_of({"wrist", "plate"}));
    v.field("approach_height_m", approach_height_m, checks::in_range(0.001, 0.2));
    v.field("approach_speed_m_s", approach_speed_m_s, checks::in_range(1e-4, 0.1));
    v.field("approach_max_travel_m", approach_max_travel_m, checks::in_range(1e-4, 0.2));
    v.field("contact_threshold_N", contact_threshold_N, checks::in_range(1e-3, 100.0));
    v.field("tare_s", tare_s, checks::in_range(0.0, 60.0));
    v.field("release_speed_m_s", release_speed_m_s, checks::in_range(1e-4, 0.2));
    v.field("move_speed_fraction", move_speed_fraction, checks::in_range(0.01, 1.0));
    v.field("capture_band_percent", capture_band_percent, checks::in_range(0.01, 50.0));
    v.field("capture_settle_s", capture_settle_s, checks::in_range(0.0, 10.0));
    v.field("press_timeout_s", press_timeout_s, checks::in_range(0.01, 600.0));
    v.field("gravity_compensation", gravity_compensation);
    v.field("max_program_steps", max_program_steps, checks::int_in_range(1, 10000000));
    v.field("bench", bench);
    v.field("program", program);
  }
};

}  // namespace testbed::scenario
