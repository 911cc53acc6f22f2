#pragma once
// The force task's section of a scenario (task.force, with its reference), beside the task that
// uses it. Header-only, the schema's way (scenario/scenario.h aggregates it).
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/checks.h"

namespace testbed::tasks {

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
    v.field("type", type, scenario::checks::one_of({"step", "square", "random_steps"}));
    v.field("low_N", low_N, scenario::checks::in_range(0.0, 1e3));
    v.field("high_N", high_N, scenario::checks::in_range(0.0, 1e3));
    v.field("step_time_s", step_time_s, scenario::checks::non_negative());
    v.field("period_s", period_s, scenario::checks::in_range(1e-3, 1e5));
    v.field("min_hold_s", min_hold_s, scenario::checks::in_range(1e-3, 1e5));
    v.field("max_hold_s", max_hold_s, scenario::checks::in_range(1e-3, 1e5));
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
    v.field("sensor", sensor, scenario::checks::one_of({"plate", "wrist"}));
    v.field("plant", plant, scenario::checks::one_of({"cell", "linear_model"}));
    v.field("tare_s", tare_s, scenario::checks::in_range(0.0, 60.0));
    v.field("approach_speed_m_s", approach_speed_m_s, scenario::checks::in_range(1e-4, 0.1));
    v.field("approach_max_travel_m", approach_max_travel_m, scenario::checks::in_range(1e-4, 0.5));
    v.field("contact_threshold_N", contact_threshold_N, scenario::checks::in_range(1e-3, 100.0));
    v.field("control_s", control_s, scenario::checks::in_range(0.0, 86400.0));
    v.field("retract_m", retract_m, scenario::checks::in_range(0.0, 0.5));
    v.field("retract_speed_m_s", retract_speed_m_s, scenario::checks::in_range(1e-4, 0.5));
    v.field("reference", reference);
  }
};

}  // namespace testbed::tasks
