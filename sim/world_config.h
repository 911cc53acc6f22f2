#pragma once
// The simulated world's section of a scenario (world:, sim only): the tool's and the plate's
// springs and the force sensors' measurement chains, as the sim backend and the runner's cell
// use them. Header-only, the schema's way (scenario/scenario.h aggregates it).
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/checks.h"

namespace testbed::sim {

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
    v.field("sample_rate_hz", sample_rate_hz, scenario::checks::in_range(0.0, 1e6));
    v.field("gain", gain, scenario::checks::in_range(0.1, 10.0));
    v.field("bias_N", bias_N, scenario::checks::in_range(-1e3, 1e3));
    v.field("noise_variance_N2", noise_variance_N2, scenario::checks::in_range(0.0, 100.0));
    v.field("arduino_adc", arduino_adc);
    v.field("moving_average_window", moving_average_window, scenario::checks::at_least(1));
    v.field("delay_samples", delay_samples, scenario::checks::at_least(0));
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
    v.field("stiffness_N_m", stiffness_N_m, scenario::checks::in_range(0.0, 1e7));
    v.field("damping_N_s_m", damping_N_s_m, scenario::checks::in_range(0.0, 1e4));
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

}  // namespace testbed::sim
