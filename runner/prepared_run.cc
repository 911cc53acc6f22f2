#include "runner/prepared_run.h"

#include "sim/model_queries.h"
#include "tasks/tracker_factory.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace testbed::runner {

using scenario::ScenarioError;

namespace {

void check_against_model(const PreparedRun& run, const sim::World& world, bool render) {
  const auto& s = run.scenario();
  const auto& src = run.loaded.sources;
  if (render && s.outputs.render.enabled) {
    for (size_t i = 0; i < s.outputs.render.cameras.size(); ++i) {
      const std::string& cam = s.outputs.render.cameras[i];
      if (!sim::has_camera(world, cam)) {
        const std::vector<std::string> names = sim::camera_names(world);
        const std::string key = fmt::format("outputs.render.cameras[{}]", i);
        throw ScenarioError(
            src.where("outputs.render.cameras"), key,
            fmt::format("the model has no camera '{}' (it has: {})", cam, fmt::join(names, ", ")));
      }
    }
    const sim::BufferSize buffer = sim::offscreen_buffer(world);
    if (s.outputs.render.width_px > buffer.width_px ||
        s.outputs.render.height_px > buffer.height_px) {
      throw ScenarioError(src.where("outputs.render.width_px"), "outputs.render.width_px",
                          fmt::format("{}x{} is larger than the model's offscreen buffer {}x{}",
                                      s.outputs.render.width_px, s.outputs.render.height_px,
                                      buffer.width_px, buffer.height_px));
    }
  }
  // In sim the paper of the scenario must be the paper of the model, or the pen draws on air.
  if (s.cell == "ur5_draw" && run.task->draws_on_paper) {
    const Eigen::Vector3d p_base_paper = sim::site_position_in(world, "paper_center", "base");
    const Eigen::Vector3d p_scenario(s.paper.center_m[0], s.paper.center_m[1], s.paper.center_m[2]);
    if ((p_base_paper - p_scenario).norm() > 1e-3) {
      throw ScenarioError(
          src.where("paper.center_m"), "paper.center_m",
          fmt::format("[{:.4f}, {:.4f}, {:.4f}] m is not where the model's paper is "
                      "([{:.4f}, {:.4f}, {:.4f}] m in the base frame)",
                      p_scenario.x(), p_scenario.y(), p_scenario.z(), p_base_paper.x(),
                      p_base_paper.y(), p_base_paper.z()));
    }
  }
}

// The physics rate the sim will run at: the scenario's timestep or the model's.
double physics_rate_hz(const scenario::Scenario& s, const hal::sim::SimCellSpec& spec) {
  if (s.physics.timestep_s > 0.0) return 1.0 / s.physics.timestep_s;
  // No copy: the backend's comes next, of this same model.
  return 1.0 / sim::model_timestep_s(spec.model_path, spec.model_use);
}

// The robot side's tool (tool:, the belief) against the simulated one (the model with world:).
std::vector<BeliefDifference> compare_tool_with_world(const PreparedRun& run,
                                                      const sim::World& world) {
  const auto& s = run.scenario();
  const auto& src = run.loaded.sources;
  const sim::ToolInModel model =
      sim::tool_in_model(world, run.cell.tool_joint, run.cell.tool_body, run.cell.tool_tip_site);
  const double k_N_m = model.stiffness_N_m;
  const double preload_N = model.preload_N;
  const double travel_m = model.travel_m;
  const double mass_kg = model.mass_kg;
  // The model's tip at rest in the flange frame.
  const Eigen::Vector3d& tip_world = model.p_tool0_tip_m;
  const Eigen::Vector3d tip_belief(s.tool.tip_offset_m[0], s.tool.tip_offset_m[1],
                                   s.tool.tip_offset_m[2]);
  const double tip_error_m = (tip_belief - tip_world).norm();
  // Millimetre resolution of micrometres: the model's float sums leave 1e-22 where 0 is meant.
  const auto vec = [](const Eigen::Vector3d& v) {
    const auto r = [](double x) { return std::abs(x) < 1e-9 ? 0.0 : x; };
    return fmt::format("[{:.4g}, {:.4g}, {:.4g}] m", r(v.x()), r(v.y()), r(v.z()));
  };
  if (tip_error_m > travel_m) {
    throw ScenarioError(
        src.where("tool.tip_offset_m"), "tool.tip_offset_m",
        fmt::format("{} puts the tip {:.1f} mm from the model's tool tip ({} from tool0), more "
                    "than the tool's travel ({:.1f} mm): the tool would never touch, or be "
                    "crushed",
                    vec(tip_belief), tip_error_m * 1e3, vec(tip_world), travel_m * 1e3));
  }
  std::vector<BeliefDifference> d;
  const auto differs = [](double a, double b) {
    return std::abs(a - b) > 1e-9 * (1 + std::abs(b));
  };
  if (tip_error_m > 1e-9) d.push_back({"tool.tip_offset_m", vec(tip_belief), vec(tip_world)});
  if (differs(s.tool.spring_stiffness_N_m, k_N_m)) {
    d.push_back({"tool.spring_stiffness_N_m", fmt::format("{} N/m", s.tool.spring_stiffness_N_m),
                 fmt::format("{} N/m", k_N_m)});
  }
  if (differs(s.tool.spring_preload_N, preload_N)) {
    d.push_back({"tool.spring_preload_N", fmt::format("{} N", s.tool.spring_preload_N),
                 fmt::format("{:.6g} N", preload_N)});
  }
  if (differs(s.tool.travel_m, travel_m)) {
    d.push_back(
        {"tool.travel_m", fmt::format("{} m", s.tool.travel_m), fmt::format("{} m", travel_m)});
  }
  if (differs(s.tool.tip_mass_kg, mass_kg)) {
    d.push_back({"tool.tip_mass_kg", fmt::format("{} kg", s.tool.tip_mass_kg),
                 fmt::format("{} kg", mass_kg)});
  }
  return d;
}

// world: and physics: describe the simulation; with no simulated device they would configure
// nothing, so giving one is an error rather than a key that silently does nothing.
void check_sim_only_keys(const PreparedRun& run) {
  const auto& s = run.scenario();
  if (hal::backends::backend_of(s.devices.arm).simulated_world) return;
  for (const char* section : {"world", "physics"}) {
    if (const auto key = run.loaded.sources.given_key_under(section)) {
      throw ScenarioError(run.loaded.sources.where(*key), *key,
                          fmt::format("sim only (it configures the simulated world), and the arm "
                                      "is on backend '{}': remove it or run the arm in sim",
                                      s.devices.arm.backend));
    }
  }
}

}  // namespace

PreparedRun prepare_run(const std::filesystem::path& scenario_file,
                        const std::vector<std::string>& overrides, bool render) {
  scenario::LoadedScenario loaded = scenario::load_scenario(scenario_file, overrides);
  Cell cell = make_cell(loaded);
  PreparedRun run{std::move(loaded), std::move(cell), {}, {}, {}, {}, {}, {}, {}};
  run.task = tasks::find_task(run.scenario().task.type);  // the schema knows every row's name
  const auto& s = run.scenario();
  const auto& src = run.loaded.sources;
  // Without renders the sim compiles the model for physics alone (the same physics, fewer
  // geoms to move each step). An arm off the sim loads the whole model for its keyframe.
  const bool renders = render && s.outputs.render.enabled;
  const bool simulated_arm = hal::backends::backend_of(s.devices.arm).simulated_world;
  run.cell.sim_spec.model_use =
      renders || !simulated_arm ? sim::ModelUse::kFull : sim::ModelUse::kPhysicsOnly;

  hal::backends::CellContext context;
  context.cell = s.cell;
  context.arm_info = {run.cell.robot.joint_names, run.cell.robot.q_min_rad,
                      run.cell.robot.q_max_rad, run.cell.robot.max_joint_speed_rad_s};
  context.control_period_s = s.control.period_s();
  context.watchdog_s = s.control.watchdog_limit_s();
  context.flange_pose = [chain = run.cell.robot.chain](const Eigen::VectorXd& q) {
    return chain.flange_pose(q);
  };
  context.sim_spec = run.cell.sim_spec;
  context.scenario_dir = run.loaded.file.parent_path();
  context.force_sensors = run.cell.force_sensors;
  hal::backends::resolve_followers(run.loaded.scenario.devices, context);
  context.fingerprint_sensor_ids = run.cell.sim_spec.fingerprint.sensor_ids;
  try {
    hal::backends::check_devices(s.devices, context);
  } catch (const hal::backends::BackendConfigError& e) {
    throw ScenarioError(src.where(e.key()), e.key(), e.what());
  }
  check_sim_only_keys(run);

  run.task->check(run.loaded,
                  [&run] { return physics_rate_hz(run.scenario(), run.cell.sim_spec); });

  // The model is loaded for every backend: it holds the home keyframe and the cameras.
  std::unique_ptr<sim::World> model_only;
  hal::backends::AssembledRig assembled;
  try {
    if (simulated_arm) {
      assembled = hal::backends::assemble_rig(s.devices, context);
      run.sim = assembled.sim;
    } else {
      model_only = std::make_unique<sim::World>(run.cell.model_path);
    }
  } catch (const sim::SimError& e) {
    throw ScenarioError(src.where(s.model.empty() ? "cell" : "model"),
                        s.model.empty() ? "cell" : "model", e.what());
  }
  const sim::World& world = run.sim ? run.sim->world() : *model_only;
  check_against_model(run, world, render);
  if (run.sim) run.belief_differences = compare_tool_with_world(run, world);

  run.tool = tool::ToolModel::from(s.tool);
  if (s.task.home_q_rad.empty()) {
    run.home_q_rad = sim::keyframe_joints(world, run.cell.robot.joint_names);
  } else {
    run.home_q_rad = Eigen::Map<const Eigen::VectorXd>(s.task.home_q_rad.data(), 6);
  }
  for (Eigen::Index i = 0; i < 6; ++i) {
    if (run.home_q_rad[i] < run.cell.robot.q_min_rad[i] ||
        run.home_q_rad[i] > run.cell.robot.q_max_rad[i]) {
      throw ScenarioError(
          src.where("task.home_q_rad"), "task.home_q_rad",
          fmt::format("joint {} = {} rad is outside its limits", i, run.home_q_rad[i]));
    }
  }
  run.plan = run.task->plan(run.setup());
  // The controller rejects bad gains here, before anything moves.
  try {
    tasks::make_pose_tracker(s, run.cell.robot, run.tool);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(src.where("controller"), "controller", e.what());
  }

  if (!run.sim) {
    // Arms without a model of their own start where the model's home keyframe stands.
    context.q_initial_rad = sim::keyframe_joints(world, run.cell.robot.joint_names);
    assembled = hal::backends::assemble_rig(s.devices, context);
  }
  run.rig_ = std::move(assembled.rig);
  run.task->check_rig(run.setup(), run.rig());
  return run;
}

tasks::TaskSetup PreparedRun::setup() const {
  tasks::TaskSetup setup{loaded, cell.robot, tool, home_q_rad, {}};
  if (sim) {
    setup.model_site_in_base =
        [backend = sim](const std::string& site) -> std::optional<Eigen::Vector3d> {
      if (!sim::has_site(backend->world(), site)) return std::nullopt;
      return sim::site_position_in(backend->world(), site, "base");
    };
  }
  return setup;
}

}  // namespace testbed::runner
