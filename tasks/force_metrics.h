#pragma once
// Step-response metrics of a force-control run (thesis Table 3.1: rise 10-90 % and 5-95 %,
// overshoot, settling 5 % and 2 %, plus steady-state error and peak), one set per reference
// step, each over the record from its step to the next one.
//   * on the true force when the trace has it (sim), which is what the sensor under test feels.
//     The measurement noise, fed back by the controller, moves it too (its "noise floor"): the
//     settling bands are widened by 3 standard deviations of the true force over the last 30 %
//     of the window (noise_floor_N), so that a 0.03 N jitter does not count as "never settled
//     within 2 %" (0.1 N) while a slow tail still does; the widening is capped at 2 % of the
//     step, so an oscillation cannot pass for noise. Noise-free runs have a
//     floor of ~0 and the bands are exactly 5 % / 2 % of the step;
//   * and on the measured (noisy, delayed) force, smoothed by a centred 5-sample average, with
//     the band widened by noise_band_N, as a lab without ground truth would measure it.
// And the RLS estimates (impedance controller) averaged over the last 20 % of the record.
#include <limits>
#include <vector>

#include "analysis/step_metrics.h"
#include "tasks/force_reference.h"
#include "tasks/force_task.h"

namespace testbed::tasks {

struct ForceStepResult {
  ForceStep step;
  bool has_true = false;
  analysis::StepMetrics on_true;  // valid iff has_true
  analysis::StepMetrics on_measured;
  double peak_true_N = std::numeric_limits<double>::quiet_NaN();
  double peak_measured_N = 0.0;
  double noise_floor_N = 0.0;  // std of the true force over the window's last 30 %
  double samples = 0;
};

struct ForceRunSummary {
  std::vector<ForceStepResult> steps;  // the steps the record reached
  bool has_rls = false;
  double stiffness_estimate_N_m = std::numeric_limits<double>::quiet_NaN();
  double damping_estimate_N_s_m = std::numeric_limits<double>::quiet_NaN();
  double rms_error_true_N = std::numeric_limits<double>::quiet_NaN();  // whole record
};

ForceRunSummary summarise_force_run(const ForceTrace& trace, const std::vector<ForceStep>& steps,
                                    double noise_band_N);

}  // namespace testbed::tasks
