#pragma once
// What a scenario's `cell:` means: which model file, which robot, which model entities make the
// devices. The one place that knows both the scenario names and the model names.
#include <filesystem>
#include <string>
#include <vector>

#include "hal/sim/sim_backend.h"
#include "kinematics/robots.h"
#include "scenario/loader.h"

namespace testbed::runner {

struct Cell {
  kinematics::RobotSpec robot;
  std::filesystem::path model_path;
  hal::sim::SimCellSpec sim_spec;
  std::string paper_or_surface_site;  // where the work surface is, for checks against the model
  // The tool in the model: its spring joint, the site at its tip at rest, its moving body.
  std::string tool_joint, tool_tip_site, tool_body;
  std::vector<std::string> force_sensors;  // the cell's sensor devices (devices: names)
  // The IRB120 cell's truth probes (empty elsewhere): the work surface's spring (the plate's
  // load cell, in series with the tool's), and the wrist sensor's site with the body it carries.
  std::string surface_joint, wrist_sensor_site, wrist_load_body;
};

// Finds the model file: the scenario's `model:` (relative to the scenario file, then the
// working directory) or models/<cell>.xml in the models folder; throws ScenarioError.
std::filesystem::path resolve_model_path(const scenario::LoadedScenario& loaded);

Cell make_cell(const scenario::LoadedScenario& loaded);

// The models folder: $TESTBED_MODELS_DIR, else ../models next to the executable, else the
// source tree's models/ (compiled in).
std::filesystem::path models_dir();

}  // namespace testbed::runner
