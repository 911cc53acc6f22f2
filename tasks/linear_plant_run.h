#pragma once
// The force loop closed on a linear model instead of the robot (`task.force.plant:
// linear_model`), as the thesis simulated its controllers on the identified model (eq. 4.1)
// with measurement noise and moving-average filters (ch. 3.3). Each control cycle k, t_k = k dt:
//   y_true_k = C x_k                         (N; the plant starts at rest, x_0 = 0, y = 0)
//   y_meas_k = sensor.step(y_true_k)         (the same sensor chain as the cell's loop sensor)
//   u_k      = controller.update({y_meas_k, has_motion = false}, {reference.at(t_k)}, dt)
//   x_{k+1}  = A x_k + B u_k
// for t_k < control_s (the force_control phase of tasks/force_task.h, from contact on: no home
// move, tare, approach or retract). There is no tare, so a sensor bias stays in y_meas.
// A true force beyond +-max_force_N (or a non-finite one) ends the run as a safety stop before
// the controller sees it: an unstable loop ends cleanly with finite records. A force below
// -max_force_N would on the rig be the tool long off the surface: the linear model has no
// contact to lose, so it is stopped the same way.
//
// Outputs, as the force task's (tasks/force_task.h) for the force_control phase:
//   metrics.trace   one sample per cycle: t_s since control start, reference_N, measured_N,
//                   true_N, velocity_m_s (u), RLS estimates from controller.diagnostics()
//   metrics         cycles, t_end_s, one "force_control" phase, force maxima, solve times, QP
//                   non-convergence; t_contact_s = t_control_start_s = 0 (the time base)
//   log_csv         tasks/force_log.h's columns, phase 3 on every row; position_cmd_m is the
//                   integral of u; robot-only columns (measured position, speed scale, the cell's
//                   two sensors, joints, tip) are NaN. Empty path: no log.
#include <filesystem>
#include <string>
#include <vector>

#include "controllers/force/discrete_model.h"
#include "controllers/force/force_controller.h"
#include "sensing/sensor_model.h"
#include "tasks/force_reference.h"
#include "tasks/force_task.h"

namespace testbed::tasks {

struct LinearPlantRunSettings {
  double control_s = 3.0;     // how long the loop runs [s]
  double max_force_N = 20.0;  // |true force| above it stops the run as a safety stop
  // Joint names of the robot the scenario names, so the log has the same q columns as a cell
  // run (all NaN); empty: no joint columns.
  std::vector<std::string> joint_names;
};

struct LinearPlantOutcome {
  bool force_limit_hit = false;
  double t_end_s = 0.0;  // since control start: control_s, or the cycle the limit was hit
  std::string message;   // "completed" or why the run stopped
};

// Throws std::invalid_argument when dt_s <= 0, the plant's A, B, C do not fit together, the
// plant's dt_s (when set) or the sensor's update rate is not the control rate 1 / dt_s.
LinearPlantOutcome run_linear_plant(const controllers::force::DiscreteModel& plant,
                                    controllers::force::ForceController& controller,
                                    sensing::SensorModel& sensor,
                                    const ForceReferenceProfile& reference,
                                    const LinearPlantRunSettings& settings, double dt_s,
                                    const std::filesystem::path& log_csv, ForceRunMetrics& metrics);

}  // namespace testbed::tasks
