#pragma once
// The tasks by name (task.type): each row checks its settings (ScenarioError naming the key),
// makes its plan, runs it on the rig and measures it (its metrics.json sections and the files
// it writes). The runner (runner/) looks the scenario's task up here and knows no task by name.
// Backend-agnostic, as all of tasks/: what only a simulator knows (true forces, the model's
// sites and contact) comes in as optional probes (TaskTruth, TaskSetup::model_site_in_base).
#include <Eigen/Geometry>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hal/rig.h"
#include "kinematics/robots.h"
#include "scenario/loader.h"
#include "tasks/control_loop.h"
#include "tasks/fingerprint_program.h"
#include "tasks/motion_plan.h"
#include "tasks/task_runner.h"
#include "tool/ink_recorder.h"
#include "tool/tool_model.h"

namespace testbed::tasks {

// What a task's plan is made from: the scenario as loaded (for error locations), the robot
// side's robot and tool, the home pose.
struct TaskSetup {
  const scenario::LoadedScenario& loaded;
  const kinematics::RobotSpec& robot;
  const tool::ToolModel& tool;
  const Eigen::VectorXd& home_q_rad;
  // In sim: where a model site is (m, base frame), nullopt when the model has no such site.
  // Null when the arm is not simulated (nothing to compare with).
  std::function<std::optional<Eigen::Vector3d>(const std::string& site)> model_site_in_base;

  const scenario::Scenario& scenario() const { return loaded.scenario; }
};

struct TaskPlan {
  MotionPlan motion;                               // the drawing and posing tasks
  std::shared_ptr<const CompiledProgram> program;  // fingerprint_program
  std::vector<std::string> files;  // what the task adds to the run folder (names, for the user)
};

// The contact's true stiffness and damping in the sim (probe in series with the plate's load
// cell, low-frequency limit).
struct ContactTruth {
  double stiffness_N_m = 0.0;
  double damping_N_s_m = 0.0;
};

// What hangs on the wrist sensor in the model: mass and centre of mass in the sensor's frame.
struct WristLoadTruth {
  double mass_kg = 0.0;
  Eigen::Vector3d p_sensor_com_m = Eigen::Vector3d::Zero();
};

// Sim-only probes (unset on hardware): the true forces (N, compressive > 0) and the model's
// contact and wrist load, for the logs and the metrics' truth columns.
struct TaskTruth {
  bool simulated = false;
  std::function<double()> plate_force_N, wrist_force_N;
  // The true normal force on a bench fingerprint sensor (by name); null without one in sim.
  std::function<double(const std::string& sensor)> fingerprint_contact_N;
  std::function<ContactTruth()> contact;
  std::function<WristLoadTruth()> wrist_load;  // at the world's state when called
};

struct TaskRun {
  hal::Rig& rig;
  const TaskSetup& setup;
  const TaskPlan& plan;
  const RunOptions& options;
  std::filesystem::path out_dir;
  tool::InkRecorder& ink;  // the run's ink (written to ink.csv in the drawing cell)
  TaskTruth truth;
};

struct TaskResult {
  RunOutcome outcome;
  RunMetrics run;                 // cycles, phases (and the drawing tasks' tracking)
  std::optional<LoopStats> loop;  // the control loop's timing (none without a rig loop)
  nlohmann::json sections = nlohmann::json::object();  // metrics.json's task sections
};

// Someone at the robot (the teach step of parallel_lines with teach_in_freedrive).
struct OperatorInput {
  std::function<bool()> confirmed;  // true once when the operator pressed Enter; never blocks
  std::ostream* prompts = nullptr;  // where the instructions go (null: nowhere)
};

// A step before the run that failed (the rig is stopped): bad input (exit 2) or a fault (4).
struct BeforeRunFailure {
  bool bad_input = false;
  std::string message;
};

struct TaskRow {
  const char* name;
  // The task draws on the paper (its position is checked against the model's).
  bool draws_on_paper;
  // The bench fingerprint sensors the rig must have (names; empty: none).
  std::vector<std::string> (*fingerprint_sensors)(const scenario::Scenario& s);
  // The settings against each other and the cell, before anything is built (physics_rate_hz:
  // the rate the sim would step at, asked only by the tasks that need it).
  void (*check)(const scenario::LoadedScenario& loaded,
                const std::function<double()>& physics_rate_hz);
  TaskPlan (*plan)(const TaskSetup& setup);
  // The settings against the assembled rig (its arm's abilities).
  void (*check_rig)(const TaskSetup& setup, hal::Rig& rig);
  // What `testbed validate` says of the plan.
  std::string (*describe)(const scenario::Scenario& s, const TaskPlan& plan);
  // On the rig, before the run's outputs are opened: the operator's part (may replan). Null: none.
  std::optional<BeforeRunFailure> (*before_run)(hal::Rig& rig, const TaskSetup& setup,
                                                TaskPlan& plan, const OperatorInput& input);
  TaskResult (*run)(TaskRun& run);
  // After the run: the task's own files (throws what could not be written).
  void (*write_outputs)(const TaskRun& run, double pen_width_m);
};

// For the rows with nothing to do at a step.
inline void no_check(const scenario::LoadedScenario&, const std::function<double()>&) {}
inline TaskPlan no_plan(const TaskSetup&) { return {}; }
inline void no_rig_check(const TaskSetup&, hal::Rig&) {}
inline void no_outputs(const TaskRun&, double) {}
inline std::vector<std::string> no_fingerprint_sensors(const scenario::Scenario&) { return {}; }

// The row of task.type, or null for a name the schema would have refused.
const TaskRow* find_task(const std::string& type);

}  // namespace testbed::tasks
