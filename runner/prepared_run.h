#pragma once
// Everything a run needs, built from the scenario and checked before anything is written or
// moved: model, backend, rig, home pose, the task's row and plan. Any problem is a
// ScenarioError naming the file, line and key (exit code 2).
#include <memory>
#include <vector>

#include "hal/backends/backend_registry.h"
#include "hal/sim/sim_backend.h"
#include "runner/cell.h"
#include "scenario/loader.h"
#include "tasks/task_registry.h"
#include "tool/tool_model.h"

namespace testbed::runner {

// Where the robot side's tool (the scenario's tool:, the belief) differs from the simulated
// world's (the model, with world:): allowed, printed at the start and kept in metrics.json.
struct BeliefDifference {
  std::string key;  // tool.<key>
  std::string belief, world;
};

struct PreparedRun {
  scenario::LoadedScenario loaded;
  Cell cell;
  std::unique_ptr<hal::Rig> rig_;
  std::shared_ptr<hal::sim::SimBackend> sim;  // set when the arm is simulated
  tool::ToolModel tool;
  Eigen::VectorXd home_q_rad;
  const tasks::TaskRow* task = nullptr;  // the row of task.type
  tasks::TaskPlan plan;
  std::vector<BeliefDifference> belief_differences;

  hal::Rig& rig() { return *rig_; }
  const scenario::Scenario& scenario() const { return loaded.scenario; }
  // What the task's steps see of this run (refers into it: keep the run where it is).
  tasks::TaskSetup setup() const;
};

// Loads and checks; `render` says whether the renderer's needs (cameras, size) are checked.
PreparedRun prepare_run(const std::filesystem::path& scenario_file,
                        const std::vector<std::string>& overrides, bool render);

}  // namespace testbed::runner
