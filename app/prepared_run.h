#pragma once
// Everything a run needs, built from the scenario and checked before anything is written or
// moved: model, backend, rig, home pose, motion plan. Any problem is a ScenarioError naming the
// file, line and key (exit code 2).
#include <memory>
#include <vector>

#include "app/cell.h"
#include "hal/mock/mock_backend.h"
#include "hal/sim/sim_backend.h"
#include "scenario/loader.h"
#include "tasks/motion_plan.h"
#include "tasks/tool_model.h"

namespace testbed::app {

struct PreparedRun {
  scenario::LoadedScenario loaded;
  Cell cell;
  std::unique_ptr<hal::sim::SimBackend> sim;  // set when the backend is sim
  hal::mock::MockRig mock;                    // set when the backend is mock
  std::unique_ptr<hal::Rig> sim_rig;
  tasks::ToolModel tool;
  Eigen::VectorXd home_q_rad;
  tasks::MotionPlan plan;

  hal::Rig& rig() { return sim ? *sim_rig : *mock.rig; }
  const scenario::Scenario& scenario() const { return loaded.scenario; }
};

// Loads and checks; `render` says whether the renderer's needs (cameras, size) are checked.
PreparedRun prepare_run(const std::filesystem::path& scenario_file,
                        const std::vector<std::string>& overrides, bool render);

}  // namespace testbed::app
