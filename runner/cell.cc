#include "runner/cell.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>

#include "scenario/seed_streams.h"
#include "tasks/sensor_model_params.h"
#include "tasks/task_registry.h"

namespace testbed::runner {

namespace fs = std::filesystem;

fs::path models_dir() {
  if (const char* env = std::getenv("TESTBED_MODELS_DIR"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (const fs::path& candidate :
         {exe.parent_path() / "../models", exe.parent_path() / "models"}) {
      if (fs::exists(candidate / "ur5_draw.xml")) return fs::weakly_canonical(candidate);
    }
  }
  return TESTBED_SOURCE_MODELS_DIR;
}

fs::path resolve_model_path(const scenario::LoadedScenario& loaded) {
  const scenario::Scenario& s = loaded.scenario;
  if (s.model.empty()) {
    fs::path p = models_dir() / (s.cell + ".xml");
    if (!fs::exists(p)) {
      throw scenario::ScenarioError(loaded.sources.where("cell"), "cell",
                                    fmt::format("model {} not found (set TESTBED_MODELS_DIR or "
                                                "model:)",
                                                p.string()));
    }
    return p;
  }
  const fs::path given(s.model);
  for (const fs::path& candidate : {given.is_absolute() ? given : loaded.file.parent_path() / given,
                                    given, models_dir() / given}) {
    if (fs::exists(candidate)) return candidate;
  }
  throw scenario::ScenarioError(loaded.sources.where("model"), "model",
                                fmt::format("model file '{}' not found", s.model));
}

Cell make_cell(const scenario::LoadedScenario& loaded) {
  const scenario::Scenario& s = loaded.scenario;
  Cell cell{s.cell == "irb120_fingerprint" ? kinematics::irb120_spec() : kinematics::ur5_spec(),
            resolve_model_path(loaded),
            {},
            s.cell == "irb120_fingerprint" ? "fp_sensor_0" : "paper_center",
            {},
            {},
            {},
            {}};
  if (s.cell == "irb120_fingerprint") {
    cell.tool_joint = "probe_rubber";
    cell.tool_tip_site = "probe_tip";
    cell.tool_body = "probe_tip";
    cell.force_sensors = {"tool_force", "plate", "wrist"};
    cell.surface_joint = "plate_load_cell";
    cell.wrist_sensor_site = "wrist_ft";
    cell.wrist_load_body = "probe_holder";
  } else {
    cell.tool_joint = "pen_slide";
    cell.tool_tip_site = "pen_tip";
    cell.tool_body = "pen";
    cell.force_sensors = {"tool_force"};
  }
  hal::sim::SimCellSpec& spec = cell.sim_spec;
  spec.model_path = cell.model_path;
  spec.arm_joints = cell.robot.joint_names;
  spec.tool_force_body = s.cell == "irb120_fingerprint" ? "probe_tip" : "pen";
  spec.timestep_s = s.physics.timestep_s;
  spec.control_period_s = s.control.period_s();
  if (s.cell == "irb120_fingerprint") {
    spec.plate_load_cell_joint = "plate_load_cell";
    spec.wrist_force_sensor = "wrist_force";
    spec.wrist_torque_sensor = "wrist_torque";
    spec.plate_sensor = tasks::sensor_model_params(s.world.sensors.plate);
    spec.wrist_sensor = tasks::sensor_model_params(s.world.sensors.wrist);
    spec.sensor_seed = scenario::stream_seed(s.seed, scenario::SeedStream::sensor_noise);
    spec.joint_springs = {
        {"probe_rubber", s.world.tool.stiffness_N_m, s.world.tool.damping_N_s_m, false},
        {"plate_load_cell", s.world.plate.stiffness_N_m, s.world.plate.damping_N_s_m, true}};
    // The bench's fingerprint sensors, for the tasks that use them (other tasks' rigs unchanged).
    const tasks::TaskRow* task = tasks::find_task(s.task.type);
    if (task && task->fingerprint_sensors != tasks::no_fingerprint_sensors) {
      spec.fingerprint.sensor_ids = task->fingerprint_sensors(s);
      spec.fingerprint.seed = scenario::stream_seed(s.seed, scenario::SeedStream::fingerprint);
    }
  } else {
    // The pen keeps its preload (its springref scales with 1/k).
    spec.joint_springs = {
        {"pen_slide", s.world.tool.stiffness_N_m, s.world.tool.damping_N_s_m, true}};
  }
  return cell;
}

}  // namespace testbed::runner
