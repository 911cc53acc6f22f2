#include "app/force_run.h"

#include "app/cell.h"

#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "tasks/force_controller_factory.h"
#include "tasks/force_metrics.h"
#include "tasks/force_task.h"
#include "tasks/linear_plant_run.h"
#include "tasks/tracker_factory.h"

namespace testbed::app {

namespace {

nlohmann::json step_json(const analysis::StepMetrics& m, double peak_N) {
  return {
      {"rise_time_10_90_s", m.rise_time_10_90_s},     {"rise_time_5_95_s", m.rise_time_5_95_s},
      {"overshoot_percent", m.overshoot_percent},     {"undershoot_percent", m.undershoot_percent},
      {"settling_time_5_s", m.settling_time_5_s},     {"settling_time_2_s", m.settling_time_2_s},
      {"steady_state_error_N", m.steady_state_error}, {"peak_force_N", peak_N}};
}

double percent_error(double estimate, double truth) { return 100.0 * (estimate - truth) / truth; }

}  // namespace

ContactTruth contact_truth(const sim::World& world) {
  const mjModel* m = world.model();
  const int probe = world.id(mjOBJ_JOINT, "probe_rubber");
  const int plate = world.id(mjOBJ_JOINT, "plate_load_cell");
  const double k1 = m->jnt_stiffness[probe], d1 = m->dof_damping[m->jnt_dofadr[probe]];
  const double k2 = m->jnt_stiffness[plate], d2 = m->dof_damping[m->jnt_dofadr[plate]];
  // Two spring-dampers in series: Z(s) = (k1 + d1 s)(k2 + d2 s) / (k1 + k2 + (d1 + d2) s);
  // Z(0) = k1 k2 / (k1 + k2), Z'(0) = (d1 k2^2 + d2 k1^2) / (k1 + k2)^2.
  return {k1 * k2 / (k1 + k2), (d1 * k2 * k2 + d2 * k1 * k1) / ((k1 + k2) * (k1 + k2))};
}

ForceRunResult run_force_task(PreparedRun& run, const tasks::RunOptions& options) {
  const scenario::Scenario& s = run.scenario();
  const scenario::ForceTaskConfig& f = s.task.force;
  const double dt = 1.0 / s.control.rate_hz;
  tasks::ForceReferenceProfile reference(f.reference, s.control.rate_hz, f.control_s,
                                         static_cast<std::uint32_t>(s.seed) + 11u);
  const scenario::SensorModelConfig& sensor =
      f.sensor == "plate" ? s.world.sensors.plate : s.world.sensors.wrist;
  ForceRunResult result;
  tasks::ForceRunMetrics linear_metrics;
  const tasks::ForceRunMetrics* metrics = &linear_metrics;
  std::unique_ptr<tasks::ForceTask> task;
  if (f.plant == "linear_model") {
    // The thesis's simulation: the controller against a linear model, with the same sensor
    // chain at the control rate; no robot moves.
    sensing::SensorModelParams p = sensor_model_params(sensor);
    p.update_rate_hz = s.control.rate_hz;
    if (p.sample_rate_hz <= 0.0) p.sample_rate_hz = s.control.rate_hz;
    sensing::SensorModel chain(p, static_cast<std::uint32_t>(s.seed) * 1000u + 7u);
    auto controller = tasks::make_force_controller(s.force_controller, dt);
    tasks::LinearPlantRunSettings settings{f.control_s, s.safety.max_tool_force_N,
                                           run.cell.robot.joint_names};
    const tasks::LinearPlantOutcome o =
        tasks::run_linear_plant(tasks::make_force_model(s.force_controller.plant, dt), *controller,
                                chain, reference, settings, dt, options.log_csv, linear_metrics);
    result.outcome.status =
        o.force_limit_hit ? tasks::RunStatus::safety_stop : tasks::RunStatus::completed;
    result.outcome.message = o.message;
    result.outcome.t_end_s = o.t_end_s;
    if (o.force_limit_hit) {
      result.outcome.violation = tasks::SafetyViolation{"tool_force", o.t_end_s, o.message};
    }
  } else {
    tasks::ForceTaskSettings settings{f, run.home_q_rad, s.task.home_speed_fraction, f.sensor};
    tasks::ForceGroundTruth truth;
    if (run.sim) {
      const hal::sim::SimBackend* sim = run.sim.get();
      truth.plate_force_N = [sim] { return sim->true_plate_force_N(); };
      truth.wrist_force_N = [sim] { return sim->true_wrist_force_z_N(); };
      truth.loop_force_N = f.sensor == "plate" ? truth.plate_force_N : truth.wrist_force_N;
    }
    const tasks::SafetyMonitor safety(s.safety, run.cell.robot, -1e9, s.tool.travel_m);
    task = std::make_unique<tasks::ForceTask>(
        run.rig(), run.cell.robot, run.tool, tasks::make_pose_tracker(s, run.cell.robot, run.tool),
        safety, tasks::make_force_controller(s.force_controller, dt), reference, settings, truth);
    result.outcome = task->run(options);
    result.loop = task->loop_stats();
    metrics = &task->metrics();
  }
  const tasks::ForceRunMetrics& m = *metrics;
  result.cycles = m.cycles;
  result.t_end_s = m.t_end_s;
  result.phases = m.phases;

  // 3 sigma of the white noise, shrunk by the 5-sample smoothing and the sensor's own filter.
  const double noise_band_N =
      3.0 * std::sqrt(sensor.noise_variance_N2 / 5.0 / sensor.moving_average_window);
  const tasks::ForceRunSummary summary =
      tasks::summarise_force_run(m.trace, reference.steps(), noise_band_N);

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
  if (run.sim && f.plant == "cell") {
    const ContactTruth contact = contact_truth(run.sim->world());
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
  for (const tasks::ForceStepResult& r : summary.steps) {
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
    const tasks::ForceStepResult& first = summary.steps.front();
    j["step"] = first.has_true ? steps[0]["true"] : steps[0]["measured"];
    j["step_measured"] = steps[0]["measured"];
  }
  j["steps"] = steps;
  result.force_control = j;
  return result;
}

}  // namespace testbed::app
