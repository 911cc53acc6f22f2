#include "tasks/force_run.h"

#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "scenario/scenario_error.h"
#include "scenario/seed_streams.h"
#include "tasks/force_controller_factory.h"
#include "tasks/force_metrics.h"
#include "tasks/force_reference.h"
#include "tasks/force_task.h"
#include "tasks/linear_plant_run.h"
#include "tasks/pose_task_metrics.h"
#include "tasks/sensor_model_params.h"
#include "tasks/tracker_factory.h"

namespace testbed::tasks {

using scenario::ScenarioError;

namespace {

nlohmann::json step_json(const analysis::StepMetrics& m, double peak_N) {
  return {
      {"rise_time_10_90_s", m.rise_time_10_90_s},     {"rise_time_5_95_s", m.rise_time_5_95_s},
      {"overshoot_percent", m.overshoot_percent},     {"undershoot_percent", m.undershoot_percent},
      {"settling_time_5_s", m.settling_time_5_s},     {"settling_time_2_s", m.settling_time_2_s},
      {"steady_state_error_N", m.steady_state_error}, {"peak_force_N", peak_N}};
}

double percent_error(double estimate, double truth) { return 100.0 * (estimate - truth) / truth; }

// The force task's settings against each other, before anything is built or moved.
void check_force_task(const scenario::LoadedScenario& loaded,
                      const std::function<double()>& physics_rate_hz) {
  const auto& s = loaded.scenario;
  const auto& src = loaded.sources;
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
  const double physics_hz = physics_rate_hz();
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
    ForceReferenceProfile(f.reference, s.control.rate_hz, f.control_s, 1u);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(src.where("task.force.reference"), "task.force.reference", e.what());
  }
  try {
    make_force_controller(s.force_controller, s.control.period_s());
    if (f.plant == "linear_model") make_force_model(s.force_controller.plant, 1.0);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(src.where("force_controller"), "force_controller", e.what());
  }
}

std::string describe_force_task(const scenario::Scenario& s, const TaskPlan&) {
  return fmt::format(
      "{} cell, force_control on the {}: {} controller, {} reference, {} s at {} Hz, force "
      "limit {} N",
      s.cell, s.task.force.plant == "cell" ? s.task.force.sensor + " sensor" : "linear model",
      s.force_controller.type, s.task.force.reference.type, s.task.force.control_s,
      s.control.rate_hz, s.safety.max_tool_force_N);
}

TaskResult run_force(TaskRun& run) {
  const scenario::Scenario& s = run.setup.scenario();
  const RunOptions& options = run.options;
  const scenario::ForceTaskConfig& f = s.task.force;
  const double dt = s.control.period_s();
  ForceReferenceProfile reference(f.reference, s.control.rate_hz, f.control_s,
                                  static_cast<std::uint32_t>(s.seed) + 11u);
  const scenario::SensorModelConfig& sensor =
      f.sensor == "plate" ? s.world.sensors.plate : s.world.sensors.wrist;
  TaskResult result;
  ForceRunMetrics m;
  if (f.plant == "linear_model") {
    // The thesis's simulation: the controller against a linear model, with the same sensor
    // chain at the control rate; no robot moves.
    sensing::SensorModelParams p = sensor_model_params(sensor);
    p.update_rate_hz = s.control.rate_hz;
    if (p.sample_rate_hz <= 0.0) p.sample_rate_hz = s.control.rate_hz;
    sensing::SensorModel chain(p,
                               scenario::stream_seed(s.seed, scenario::SeedStream::sensor_noise));
    auto controller = make_force_controller(s.force_controller, dt);
    LinearPlantRunSettings settings{f.control_s, s.safety.max_tool_force_N,
                                    run.setup.robot.joint_names};
    const LinearPlantOutcome o =
        run_linear_plant(make_force_model(s.force_controller.plant, dt), *controller, chain,
                         reference, settings, dt, options.log_csv, m);
    result.outcome.status = o.force_limit_hit ? RunStatus::safety_stop : RunStatus::completed;
    result.outcome.message = o.message;
    result.outcome.t_end_s = o.t_end_s;
    if (o.force_limit_hit) {
      result.outcome.violation = SafetyViolation{"tool_force", o.t_end_s, o.message};
    }
  } else {
    const TaskSetup& setup = run.setup;
    ForceTaskSettings settings{f, setup.home_q_rad, s.task.home_speed_fraction, f.sensor};
    ForceGroundTruth truth;
    if (run.truth.simulated) {
      truth.plate_force_N = run.truth.plate_force_N;
      truth.wrist_force_N = run.truth.wrist_force_N;
      truth.loop_force_N = f.sensor == "plate" ? truth.plate_force_N : truth.wrist_force_N;
    }
    const SafetyMonitor safety(s.safety, setup.robot, -1e9, s.tool.travel_m);
    const std::unique_ptr<CyclePlan> plan =
        make_force_plan(setup.robot, setup.tool, make_pose_tracker(s, setup.robot, setup.tool),
                        make_force_controller(s.force_controller, dt), reference, settings, truth,
                        options.duration_cap_s, m);
    LoopStats loop;
    result.outcome =
        run_plan(run.rig, setup.robot, setup.tool.X_tool0_tip, safety, *plan, options, loop);
    result.loop = loop;
  }
  result.run.cycles = m.cycles;
  result.run.t_end_s = result.outcome.t_end_s;  // the run's end, as the outcome says
  result.run.phases = m.phases;

  // 3 sigma of the white noise, shrunk by the 5-sample smoothing and the sensor's own filter.
  const double noise_band_N =
      3.0 * std::sqrt(sensor.noise_variance_N2 / 5.0 / sensor.moving_average_window);
  const ForceRunSummary summary = summarise_force_run(m.trace, reference.steps(), noise_band_N);

  nlohmann::json j{
      {"controller", s.force_controller.type},
      {"rate_hz", s.control.rate_hz},
      {"sensor", f.sensor},
      {"plant", f.plant},
      {"reference", f.reference.type},
      {"tare_offset_N", m.tare_offset_N},
      {"t_contact_s", m.t_contact_s},
      {"t_control_start_s", m.t_control_start_s},
      {"approach_travel_mm", m.approach_travel_m * 1e3},
      {"force_max_measured_N", m.force_max_measured_N},
      {"force_max_true_N", m.force_max_true_N},
      {"rms_error_true_N", summary.rms_error_true_N},
      {"speed_limited_cycles", m.speed_limited_cycles},
      {"qp_not_converged_cycles", m.qp_not_converged},
      {"solve_time_us",
       {{"mean", m.solve_count ? m.solve_time_sum_us / static_cast<double>(m.solve_count) : 0.0},
        {"max", m.solve_time_max_us},
        {"updates", m.solve_count}}},
  };
  if (run.truth.contact && f.plant == "cell") {
    const ContactTruth contact = run.truth.contact();
    j["true_stiffness_N_m"] = contact.stiffness_N_m;
    j["true_damping_N_s_m"] = contact.damping_N_s_m;
    if (summary.has_rls) {
      j["rls"] = {{"stiffness_estimate_N_m", summary.stiffness_estimate_N_m},
                  {"stiffness_error_percent",
                   percent_error(summary.stiffness_estimate_N_m, contact.stiffness_N_m)},
                  {"damping_estimate_N_s_m", summary.damping_estimate_N_s_m},
                  {"damping_error_percent",
                   percent_error(summary.damping_estimate_N_s_m, contact.damping_N_s_m)}};
    }
  } else if (summary.has_rls) {
    j["rls"] = {{"stiffness_estimate_N_m", summary.stiffness_estimate_N_m},
                {"damping_estimate_N_s_m", summary.damping_estimate_N_s_m}};
  }
  nlohmann::json steps = nlohmann::json::array();
  for (const ForceStepResult& r : summary.steps) {
    nlohmann::json e{{"t_s", r.step.t_s}, {"from_N", r.step.from_N}, {"to_N", r.step.to_N}};
    if (r.has_true) {
      e["true"] = step_json(r.on_true, r.peak_true_N);
      e["true"]["noise_floor_N"] = r.noise_floor_N;
    }
    e["measured"] = step_json(r.on_measured, r.peak_measured_N);
    steps.push_back(e);
  }
  // The headline numbers: the first step, on the true force where there is one.
  if (!summary.steps.empty()) {
    const ForceStepResult& first = summary.steps.front();
    j["step"] = first.has_true ? steps[0]["true"] : steps[0]["measured"];
    j["step_measured"] = steps[0]["measured"];
  }
  j["steps"] = steps;
  result.sections["force"] = {{"tool_force_max_N", j["force_max_measured_N"]}};
  result.sections["force_control"] = j;
  return result;
}

// The run on the rig or the model; anything unexpected still ends with a safe stop.
TaskResult run_force_task(TaskRun& run) {
  try {
    return run_force(run);
  } catch (const std::exception& e) {
    run.rig.stop();
    TaskResult result;
    result.outcome = {RunStatus::hardware_fault, e.what(), run.rig.clock().time_s(), {}};
    result.sections["force"] = {{"tool_force_max_N", nullptr}};
    result.sections["force_control"] = nullptr;
    return result;
  }
}

}  // namespace

const TaskRow kForceControlTask{
    "force_control",     false,   no_fingerprint_sensors, check_force_task, no_plan, no_rig_check,
    describe_force_task, nullptr, run_force_task,         no_outputs};

}  // namespace testbed::tasks
