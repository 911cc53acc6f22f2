#include "tasks/linear_plant_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "outputs/csv_writer.h"
#include "tasks/force_log.h"

namespace testbed::tasks {

namespace {

bool same_rate(double a_hz, double b_hz) { return std::abs(a_hz - b_hz) <= 1e-9 * b_hz; }

void validate(const controllers::force::DiscreteModel& plant, const sensing::SensorModel& sensor,
              double dt_s) {
  if (!(dt_s > 0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("run_linear_plant: dt_s must be finite and > 0");
  }
  const int n = plant.states();
  if (n == 0 || plant.A.cols() != n || plant.B.size() != n || plant.C.size() != n) {
    throw std::invalid_argument(
        fmt::format("run_linear_plant: plant A {}x{}, B {}, C {} do not fit together",
                    plant.A.rows(), plant.A.cols(), plant.B.size(), plant.C.size()));
  }
  // A model identified at one rate is a different plant at another.
  if (plant.dt_s > 0 && !same_rate(1.0 / plant.dt_s, 1.0 / dt_s)) {
    throw std::invalid_argument(
        fmt::format("run_linear_plant: the plant's sample time {} s is not the control period {} s",
                    plant.dt_s, dt_s));
  }
  // The sensor's sample-and-hold counts step() calls: one per control cycle.
  if (!same_rate(sensor.params().update_rate_hz, 1.0 / dt_s)) {
    throw std::invalid_argument(fmt::format(
        "run_linear_plant: the sensor's update rate {} Hz is not the control rate {} Hz",
        sensor.params().update_rate_hz, 1.0 / dt_s));
  }
}

}  // namespace

LinearPlantOutcome run_linear_plant(const controllers::force::DiscreteModel& plant,
                                    controllers::force::ForceController& controller,
                                    sensing::SensorModel& sensor,
                                    const ForceReferenceProfile& reference,
                                    const LinearPlantRunSettings& settings, double dt_s,
                                    const std::filesystem::path& log_csv,
                                    ForceRunMetrics& metrics) {
  validate(plant, sensor, dt_s);
  metrics = {};
  metrics.t_contact_s = 0.0;
  metrics.t_control_start_s = 0.0;
  metrics.phases.push_back({to_string(ForcePhase::force_control), 0.0, 0.0});
  const std::vector<std::string> columns = force_log_columns(settings.joint_names);
  std::unique_ptr<outputs::CsvWriter> log;
  if (!log_csv.empty()) log = std::make_unique<outputs::CsvWriter>(log_csv, columns);

  LinearPlantOutcome outcome;
  const auto finish = [&](double t_end_s, bool limit_hit, std::string message) {
    outcome.force_limit_hit = limit_hit;
    outcome.t_end_s = t_end_s;
    outcome.message = std::move(message);
    metrics.t_end_s = t_end_s;
    metrics.phases.back().t_end_s = t_end_s;
    if (log) log->flush();
    return outcome;
  };

  // force_max_true_N starts as NaN (no ground truth yet), which std::max would keep.
  const auto raise_max_true = [&](double true_N) {
    metrics.force_max_true_N =
        std::isnan(metrics.force_max_true_N) ? true_N : std::max(metrics.force_max_true_N, true_N);
  };

  controller.reset();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(plant.states());
  double position_cmd_m = 0.0;
  std::vector<double> row(columns.size(), kNaN);
  // Whole cycles with t_k < control_s, the same count as the force task's (tasks/force_task.h)
  // force_control phase.
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt_s;
    if (t >= settings.control_s - 1e-9) return finish(t, false, "completed");
    const double true_N = plant.C.dot(x);
    if (!std::isfinite(true_N) || std::abs(true_N) > settings.max_force_N) {
      if (std::isfinite(true_N)) raise_max_true(true_N);
      return finish(t, true,
                    fmt::format("safety stop (tool_force) at t={:.3f} s: true force {:.4g} N "
                                "beyond the {} N limit",
                                t, true_N, settings.max_force_N));
    }
    const double measured_N = sensor.step(true_N);
    const double reference_N = reference.at(t);
    controllers::force::ForceMeasurement m;
    m.force_N = measured_N;
    m.has_motion = false;  // a model's states are not the tool's position
    const auto t0 = std::chrono::steady_clock::now();
    const controllers::force::ForceCommand cmd = controller.update(m, {reference_N}, dt_s);
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    const controllers::force::ForceControllerDiagnostics diag = controller.diagnostics();
    const double u_m_s = cmd.velocity_m_s;
    x = plant.A * x + plant.B * u_m_s;
    position_cmd_m += u_m_s * dt_s;

    ++metrics.cycles;
    metrics.force_max_measured_N = std::max(metrics.force_max_measured_N, measured_N);
    raise_max_true(true_N);
    record_control_update(metrics, t, reference_N, measured_N, true_N, u_m_s, diag, us);

    if (log) {
      // The first 12 columns of force_log_columns(); the rest are the robot's and stay NaN.
      const double values[] = {t,
                               static_cast<double>(ForcePhase::force_control),
                               reference_N,
                               measured_N,
                               true_N,
                               u_m_s,
                               position_cmd_m,
                               kNaN,
                               diag.stiffness_estimate_N_m,
                               diag.damping_estimate_N_s_m,
                               diag.offset_estimate_N,
                               static_cast<double>(diag.qp_iterations)};
      std::copy(std::begin(values), std::end(values), row.begin());
      log->row(row);
    }
  }
}

}  // namespace testbed::tasks
