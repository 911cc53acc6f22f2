#include "app/prepared_run.h"

#include "app/fingerprint_run.h"
#include "tasks/force_controller_factory.h"
#include "tasks/force_reference.h"
#include "tasks/image_plan.h"
#include "tasks/tracker_factory.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace testbed::app {

using scenario::ScenarioError;

namespace {

// The arm's joints in the model's "home" keyframe: where the robot stands at the start in sim,
// and the default home pose.
Eigen::VectorXd keyframe_joints(const sim::World& world, const std::vector<std::string>& joints) {
  const mjModel* m = world.model();
  const int key = world.id(mjOBJ_KEY, "home");
  Eigen::VectorXd q(static_cast<Eigen::Index>(joints.size()));
  for (size_t i = 0; i < joints.size(); ++i) {
    q[static_cast<Eigen::Index>(i)] =
        m->key_qpos[key * m->nq + world.joint_qpos_address(joints[i])];
  }
  return q;
}

void check_against_model(const PreparedRun& run, const sim::World& world, bool render) {
  const auto& s = run.scenario();
  const auto& src = run.loaded.sources;
  if (render && s.outputs.render.enabled) {
    const mjModel* m = world.model();
    for (size_t i = 0; i < s.outputs.render.cameras.size(); ++i) {
      const std::string& cam = s.outputs.render.cameras[i];
      if (!world.has(mjOBJ_CAMERA, cam)) {
        std::vector<std::string> names;
        names.reserve(static_cast<size_t>(m->ncam));
        for (int c = 0; c < m->ncam; ++c) names.emplace_back(mj_id2name(m, mjOBJ_CAMERA, c));
        const std::string key = fmt::format("outputs.render.cameras[{}]", i);
        throw ScenarioError(
            src.where("outputs.render.cameras"), key,
            fmt::format("the model has no camera '{}' (it has: {})", cam, fmt::join(names, ", ")));
      }
    }
    if (s.outputs.render.width_px > m->vis.global.offwidth ||
        s.outputs.render.height_px > m->vis.global.offheight) {
      throw ScenarioError(src.where("outputs.render.width_px"), "outputs.render.width_px",
                          fmt::format("{}x{} is larger than the model's offscreen buffer {}x{}",
                                      s.outputs.render.width_px, s.outputs.render.height_px,
                                      m->vis.global.offwidth, m->vis.global.offheight));
    }
  }
  // In sim the paper of the scenario must be the paper of the model, or the pen draws on air.
  if (s.cell == "ur5_draw" && s.task.type != "hold") {
    const Eigen::Vector3d p_base_paper =
        (world.site_pose_W("base").inverse() * world.site_pose_W("paper_center")).translation();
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
  return 1.0 / sim::shared_model(spec.model_path, spec.model_use)->opt.timestep;
}

// The force task's settings against each other, before anything is built or moved.
void check_force_task(const PreparedRun& run) {
  const auto& s = run.scenario();
  const auto& src = run.loaded.sources;
  const scenario::ForceTaskConfig& f = s.task.force;
  if (s.cell != "irb120_fingerprint") {
    throw ScenarioError(src.where("task.type"), "task.type",
                        "force_control is the IRB120 probing task (cell: irb120_fingerprint)");
  }
  const double limit_N = s.safety.max_tool_force_N;
  for (const auto& [key, value] : {std::pair{"task.force.reference.high_N", f.reference.high_N},
                                   std::pair{"task.force.reference.low_N", f.reference.low_N}}) {
    if (value >= limit_N) {
      throw ScenarioError(src.where(key), key,
                          fmt::format("{} N is not below the force limit "
                                      "safety.max_tool_force_N = {} N",
                                      value, limit_N));
    }
  }
  if (f.contact_threshold_N >= limit_N) {
    throw ScenarioError(
        src.where("task.force.contact_threshold_N"), "task.force.contact_threshold_N",
        fmt::format("{} N is not below the force limit {} N", f.contact_threshold_N, limit_N));
  }
  if (f.tare_s * s.control.rate_hz < 2.0 - 1e-9) {
    throw ScenarioError(
        src.where("task.force.tare_s"), "task.force.tare_s",
        fmt::format("{} s is less than two control periods at {} Hz", f.tare_s, s.control.rate_hz));
  }
  const double physics_hz = physics_rate_hz(s, run.cell.sim_spec);
  for (const auto& [key, sensor] :
       {std::pair{"world.sensors.plate.sample_rate_hz", &s.world.sensors.plate},
        std::pair{"world.sensors.wrist.sample_rate_hz", &s.world.sensors.wrist}}) {
    if (sensor->sample_rate_hz > physics_hz + 1e-9) {
      throw ScenarioError(src.where(key), key,
                          fmt::format("{} Hz is above the physics rate {} Hz (the sim cannot "
                                      "sample faster than it steps)",
                                      sensor->sample_rate_hz, physics_hz));
    }
  }
  try {
    tasks::ForceReferenceProfile(f.reference, s.control.rate_hz, f.control_s, 1u);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(src.where("task.force.reference"), "task.force.reference", e.what());
  }
  try {
    tasks::make_force_controller(s.force_controller, s.control.period_s());
    if (f.plant == "linear_model") tasks::make_force_model(s.force_controller.plant, 1.0);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(src.where("force_controller"), "force_controller", e.what());
  }
}

// The robot side's tool (tool:, the belief) against the simulated one (the model with world:).
std::vector<BeliefDifference> compare_tool_with_world(const PreparedRun& run,
                                                      const sim::World& world) {
  const auto& s = run.scenario();
  const auto& src = run.loaded.sources;
  const mjModel* m = world.model();
  const int j = world.id(mjOBJ_JOINT, run.cell.tool_joint);
  const double k_N_m = m->jnt_stiffness[j];
  const double preload_N = -k_N_m * m->qpos_spring[m->jnt_qposadr[j]];
  const double travel_m = m->jnt_range[2 * j + 1];
  const double mass_kg = m->body_mass[world.id(mjOBJ_BODY, run.cell.tool_body)];
  // The model's tip at rest in the flange frame (the tool joints rest at q = 0 at the keyframe).
  const Eigen::Vector3d tip_world =
      (world.site_pose_W("tool0").inverse() * world.site_pose_W(run.cell.tool_tip_site))
          .translation();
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

// draw_image: the image file (absolute, or relative to the scenario file) and its plan. Errors
// name the key at fault: the file for what is wrong with the picture, the placement otherwise.
tasks::MotionPlan plan_image(const PreparedRun& run) {
  const scenario::Scenario& s = run.scenario();
  const auto& src = run.loaded.sources;
  const scenario::ImageConfig& cfg = s.task.image;
  if (s.cell != "ur5_draw") {
    throw ScenarioError(src.where("task.type"), "task.type",
                        "draw_image is a UR5 drawing task (cell: ur5_draw)");
  }
  if (cfg.path.empty()) {
    throw ScenarioError(src.where("task.image"), "task.image.path",
                        "draw_image needs the image to draw (task.image.path: a PNG, JPEG or BMP)");
  }
  const std::filesystem::path given(cfg.path);
  const std::filesystem::path file =
      given.is_absolute() ? given : run.loaded.file.parent_path() / given;
  try {
    return tasks::plan_draw_image(s, run.cell.robot, run.tool, run.home_q_rad, file);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const std::string key = what.find("leaves the") != std::string::npos ? "task.image.width_m"
                            : what.find("reach") != std::string::npos
                                ? "task.image.center_on_paper_m"
                                : "task.image.path";
    throw ScenarioError(src.where(key), key, what);
  }
}

}  // namespace

PreparedRun prepare_run(const std::filesystem::path& scenario_file,
                        const std::vector<std::string>& overrides, bool render) {
  scenario::LoadedScenario loaded = scenario::load_scenario(scenario_file, overrides);
  Cell cell = make_cell(loaded);
  PreparedRun run{std::move(loaded), std::move(cell), {}, {}, {}, {}, {}, {}, {}};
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
  hal::backends::resolve_followers(run.loaded.scenario.devices);
  context.fingerprint_sensor_ids = run.cell.sim_spec.fingerprint.sensor_ids;
  try {
    hal::backends::check_devices(s.devices, context);
  } catch (const hal::backends::BackendConfigError& e) {
    throw ScenarioError(src.where(e.key()), e.key(), e.what());
  }
  check_sim_only_keys(run);

  if (s.task.type == "force_control") check_force_task(run);
  if (s.task.type == "fingerprint_program") check_fingerprint_task(run);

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
    run.home_q_rad = keyframe_joints(world, run.cell.robot.joint_names);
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
  try {
    if (s.task.type == "draw_square") {
      run.plan = tasks::plan_draw_square(s, run.cell.robot, run.tool, run.home_q_rad);
    } else if (s.task.type == "parallel_lines") {
      if (s.cell != "ur5_draw") {
        throw ScenarioError(src.where("task.type"), "task.type",
                            "parallel_lines is the UR5 drawing task (cell: ur5_draw)");
      }
      run.plan = tasks::plan_parallel_lines(s, run.cell.robot, run.tool, run.home_q_rad);
    } else if (s.task.type == "draw_image") {
      run.plan = plan_image(run);
    } else if (s.task.type == "fingerprint_program") {
      check_bench_against_model(run, world);
      run.program = std::make_shared<const tasks::CompiledProgram>(
          tasks::compile_program(run.loaded, run.cell.robot, run.tool, run.home_q_rad));
    } else {
      run.plan = tasks::plan_hold(s, run.home_q_rad);
    }
  } catch (const std::invalid_argument& e) {
    const std::string section = "task." + std::string(s.task.type == "parallel_lines" ? "lines"
                                                      : s.task.type == "draw_square"  ? "square"
                                                                                      : "type");
    throw ScenarioError(src.where(section), section, e.what());
  }
  // The controller rejects bad gains here, before anything moves.
  try {
    tasks::make_pose_tracker(s, run.cell.robot, run.tool);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(src.where("controller"), "controller", e.what());
  }

  if (!run.sim) {
    // Arms without a model of their own start where the model's home keyframe stands.
    context.q_initial_rad = keyframe_joints(world, run.cell.robot.joint_names);
    assembled = hal::backends::assemble_rig(s.devices, context);
  }
  run.rig_ = std::move(assembled.rig);
  if (s.task.type == "parallel_lines" && s.task.lines.teach_in_freedrive &&
      !run.rig().arm().supports_freedrive()) {
    throw ScenarioError(src.where("task.lines.teach_in_freedrive"), "task.lines.teach_in_freedrive",
                        fmt::format("the arm's backend '{}' has no freedrive; give the taught "
                                    "points (start_on_paper_m/end_on_paper_m or "
                                    "start_q_rad/end_q_rad)",
                                    s.devices.arm.backend));
  }
  return run;
}

}  // namespace testbed::app
