#pragma once
// The force-control task of a prepared run: builds controller, reference, tracker and safety
// from the scenario, runs it on the rig, and turns its record into metrics.json sections.
#include <nlohmann/json.hpp>

#include "app/prepared_run.h"
#include "tasks/task_runner.h"

namespace testbed::app {

struct ForceRunResult {
  tasks::RunOutcome outcome;
  long cycles = 0;
  double t_end_s = 0.0;
  nlohmann::json force_control;  // the metrics.json "force_control" section
  std::vector<tasks::PhaseRecord> phases;
  tasks::LoopStats loop;  // the control loop's timing (the linear plant has none)
};

ForceRunResult run_force_task(PreparedRun& run, const tasks::RunOptions& options);

// The contact's true stiffness and damping in the sim (probe in series with the plate's load
// cell, low-frequency limit), read off the model as loaded and changed by `world`.
struct ContactTruth {
  double stiffness_N_m = 0.0;
  double damping_N_s_m = 0.0;
};
ContactTruth contact_truth(const sim::World& world);

}  // namespace testbed::app
