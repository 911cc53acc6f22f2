// The force loop closed on a linear model (tasks/linear_plant_run.h): an ideal integrator
// against a closed-form recursion, the sensor's noise, a clean stop of an unstable loop, and the
// thesis's identified model (eq. 4.1) under its simulation PID preset.
#include "tasks/linear_plant_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include "controllers/force/pid.h"
#include "tasks/force_log.h"
#include "tasks/force_metrics.h"

namespace testbed::tasks {
namespace {

namespace cf = controllers::force;

constexpr double kDt_s = 0.02;  // the thesis's control period (50 Hz)
constexpr double kStiffness_N_m = 1818.0;
constexpr double kStep_N = 5.0;

ForceReferenceProfile step_reference(double duration_s) {
  scenario::ForceReferenceConfig c;  // step 0 -> 5 N at t = 0
  c.low_N = 0.0;
  c.high_N = kStep_N;
  return ForceReferenceProfile(c, 1.0 / kDt_s, duration_s, 1);
}

sensing::SensorModel sensor(double noise_variance_N2, int window = 1) {
  sensing::SensorModelParams p;
  p.update_rate_hz = 1.0 / kDt_s;
  p.sample_rate_hz = 1.0 / kDt_s;
  p.noise_variance_n2 = noise_variance_N2;
  p.filter_window_samples = window;
  return sensing::SensorModel(p, 7);
}

cf::ForceControllerAdapter<cf::Pid> pid(cf::PidGains gains, double max_velocity_m_s) {
  cf::PidParams p;
  p.gains = gains;
  p.min_velocity_m_s = -max_velocity_m_s;
  p.max_velocity_m_s = max_velocity_m_s;
  return {cf::Pid(p), "pid"};
}

// The thesis's eq. 4.1: A = 1 - 1.295 z^-1 + 0.003601 z^-2 + 0.2912 z^-3,
// B = 0.09522 z^-2 + 0.04814 z^-3.
cf::DiscreteModel thesis_arx() {
  return cf::make_arx_model({-1.295, 0.003601, 0.2912}, {0.0, 0.09522, 0.04814}, kDt_s);
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

Csv read_csv(const std::filesystem::path& file) {
  Csv csv;
  std::ifstream in(file);
  std::string line, cell;
  std::getline(in, line);
  for (std::stringstream s(line); std::getline(s, cell, ',');) csv.header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::stringstream s(line); std::getline(s, cell, ',');) row.push_back(std::stod(cell));
    csv.rows.push_back(row);
  }
  return csv;
}

TEST(LinearPlantRun, IntegratorStepMatchesClosedFormRecursion) {
  // F_{k+1} = F_k + Ke dt u_k with u_k = P (r - F_k): F_{k+1} = F_k + g (r - F_k).
  const cf::DiscreteModel plant = cf::make_contact_servo_model(kStiffness_N_m, 0, 0, 0, kDt_s);
  const double p = 0.4 / (kStiffness_N_m * kDt_s);  // g = 0.4
  const double g = kStiffness_N_m * kDt_s * p;
  auto controller = pid({p, 0, 0, 0}, 1.0);  // the limit is never reached (u <= 5 P = 0.055)
  sensing::SensorModel s = sensor(0.0);
  const ForceReferenceProfile reference = step_reference(1.0);
  const std::filesystem::path log = testing::TempDir() + "linear_plant_integrator.csv";
  ForceRunMetrics metrics;
  const LinearPlantOutcome out = run_linear_plant(plant, controller, s, reference,
                                                  {1.0, 20.0, {"a", "b"}}, kDt_s, log, metrics);

  EXPECT_FALSE(out.force_limit_hit) << out.message;
  EXPECT_NEAR(out.t_end_s, 1.0, 1e-12);
  ASSERT_EQ(metrics.trace.t_s.size(), 50u);  // t_k < control_s
  EXPECT_EQ(metrics.cycles, 50);
  EXPECT_EQ(metrics.solve_count, 50);
  double f_N = 0.0, position_m = 0.0;
  for (size_t k = 0; k < metrics.trace.t_s.size(); ++k) {
    EXPECT_NEAR(metrics.trace.t_s[k], k * kDt_s, 1e-12);
    EXPECT_EQ(metrics.trace.reference_N[k], kStep_N);
    EXPECT_NEAR(metrics.trace.true_N[k], f_N, 1e-12) << k;
    EXPECT_NEAR(metrics.trace.measured_N[k], f_N, 1e-12) << k;
    EXPECT_NEAR(metrics.trace.velocity_m_s[k], p * (kStep_N - f_N), 1e-12) << k;
    EXPECT_TRUE(std::isnan(metrics.trace.stiffness_estimate_N_m[k]));  // PID: no RLS
    f_N += g * (kStep_N - f_N);
  }
  EXPECT_NEAR(metrics.force_max_true_N, metrics.trace.true_N.back(), 1e-12);

  // The log: the shared columns, phase 3, position_cmd = sum u dt, NaN where only a robot has
  // a value.
  const Csv csv = read_csv(log);
  EXPECT_EQ(csv.header, force_log_columns({"a", "b"}));
  ASSERT_EQ(csv.rows.size(), 50u);
  const auto col = [&](const std::string& name) {
    return static_cast<size_t>(std::find(csv.header.begin(), csv.header.end(), name) -
                               csv.header.begin());
  };
  for (size_t k = 0; k < csv.rows.size(); ++k) {
    const std::vector<double>& r = csv.rows[k];
    ASSERT_EQ(r.size(), csv.header.size());
    EXPECT_EQ(r[col("phase")], 3.0);
    position_m += metrics.trace.velocity_m_s[k] * kDt_s;
    EXPECT_NEAR(r[col("position_cmd_m")], position_m, 1e-15);
    EXPECT_EQ(r[col("qp_iterations")], 0.0);
    for (const char* robot_only : {"position_measured_m", "speed_scale", "plate_force_N", "q_a_rad",
                                   "q_cmd_b_rad", "tip_z_m"}) {
      EXPECT_TRUE(std::isnan(r[col(robot_only)])) << robot_only;
    }
  }
  // The integrator's position is its force over the stiffness.
  EXPECT_NEAR(position_m * kStiffness_N_m, f_N, 1e-12);
}

TEST(LinearPlantRun, MeasurementNoiseHasTheSensorsVariance) {
  const cf::DiscreteModel plant = cf::make_contact_servo_model(kStiffness_N_m, 0, 0, 0, kDt_s);
  auto controller = pid({0.2 / (kStiffness_N_m * kDt_s), 0, 0, 0}, 1.0);
  sensing::SensorModel s = sensor(sensing::kThesisNoiseVarianceN2);
  const double control_s = 60.0;  // 3000 samples: the variance estimate's sd is 2.6 %
  const ForceReferenceProfile reference = step_reference(control_s);
  ForceRunMetrics metrics;
  const LinearPlantOutcome out =
      run_linear_plant(plant, controller, s, reference, {control_s, 20.0, {}}, kDt_s, {}, metrics);
  ASSERT_FALSE(out.force_limit_hit) << out.message;
  const ForceTrace& tr = metrics.trace;
  ASSERT_GE(tr.t_s.size(), 2000u);
  double sum = 0.0, sum2 = 0.0;
  for (size_t k = 0; k < tr.t_s.size(); ++k) {
    const double e = tr.measured_N[k] - tr.true_N[k];
    sum += e;
    sum2 += e * e;
  }
  const double n = static_cast<double>(tr.t_s.size());
  const double variance = sum2 / n - (sum / n) * (sum / n);
  EXPECT_NEAR(variance, sensing::kThesisNoiseVarianceN2, 0.15 * sensing::kThesisNoiseVarianceN2);
}

void expect_finite(const ForceRunMetrics& m) {
  for (const std::vector<double>* v : {&m.trace.t_s, &m.trace.reference_N, &m.trace.measured_N,
                                       &m.trace.true_N, &m.trace.velocity_m_s}) {
    for (double x : *v) ASSERT_TRUE(std::isfinite(x));
  }
  EXPECT_TRUE(std::isfinite(m.force_max_true_N));
  EXPECT_TRUE(std::isfinite(m.force_max_measured_N));
  EXPECT_TRUE(std::isfinite(m.t_end_s));
}

TEST(LinearPlantRun, UnstableGainEndsInACleanForceStop) {
  // g = 3: the closed-loop pole 1 - g = -2 doubles the error every sample, alternating sign.
  const cf::DiscreteModel plant = cf::make_contact_servo_model(kStiffness_N_m, 0, 0, 0, kDt_s);
  auto controller = pid({3.0 / (kStiffness_N_m * kDt_s), 0, 0, 0}, 1e3);
  sensing::SensorModel s = sensor(0.0);
  const ForceReferenceProfile reference = step_reference(3.0);
  const std::filesystem::path log = testing::TempDir() + "linear_plant_unstable.csv";
  ForceRunMetrics metrics;
  const LinearPlantOutcome out =
      run_linear_plant(plant, controller, s, reference, {3.0, 20.0, {}}, kDt_s, log, metrics);
  EXPECT_TRUE(out.force_limit_hit);
  EXPECT_LT(out.t_end_s, 0.2);  // 5 (1 - (-2)^k) passes 20 N at k = 3
  EXPECT_EQ(metrics.t_end_s, out.t_end_s);
  EXPECT_NE(out.message.find("tool_force"), std::string::npos) << out.message;
  expect_finite(metrics);
  EXPECT_GT(metrics.force_max_true_N, 20.0);  // the sample that tripped the limit
  for (const std::vector<double>& r : read_csv(log).rows) {
    EXPECT_LE(std::abs(r[4]), 20.0);  // force_true_N: the log ends before the limit
  }
}

TEST(LinearPlantRun, NegativeDivergenceStopsToo) {
  // A wrong-sign gain drives the model's force negative without bound: the rig would have lifted
  // off long before, the run stops at -max_force_N.
  const cf::DiscreteModel plant = cf::make_contact_servo_model(kStiffness_N_m, 0, 0, 0, kDt_s);
  auto controller = pid({-0.5 / (kStiffness_N_m * kDt_s), 0, 0, 0}, 1e3);
  sensing::SensorModel s = sensor(0.0);
  const ForceReferenceProfile reference = step_reference(3.0);
  ForceRunMetrics metrics;
  const LinearPlantOutcome out =
      run_linear_plant(plant, controller, s, reference, {3.0, 20.0, {}}, kDt_s, {}, metrics);
  EXPECT_TRUE(out.force_limit_hit);
  expect_finite(metrics);
}

TEST(LinearPlantRun, RejectsRateMismatches) {
  const cf::DiscreteModel plant = thesis_arx();
  auto controller = pid(cf::PidGains::thesis_simulation(), 1.0);
  const ForceReferenceProfile reference = step_reference(1.0);
  ForceRunMetrics metrics;
  sensing::SensorModel s = sensor(0.0);
  EXPECT_THROW(
      run_linear_plant(plant, controller, s, reference, {1.0, 20.0, {}}, 0.01, {}, metrics),
      std::invalid_argument);  // the model is identified at 50 Hz
  sensing::SensorModelParams p;
  p.update_rate_hz = 1000.0;
  sensing::SensorModel fast(p);
  EXPECT_THROW(
      run_linear_plant(plant, controller, fast, reference, {1.0, 20.0, {}}, kDt_s, {}, metrics),
      std::invalid_argument);
}

struct ThesisRun {
  LinearPlantOutcome outcome;
  ForceRunSummary summary;
};

ThesisRun run_thesis_pid(double max_velocity, double noise_variance_N2, int window) {
  auto controller = pid(cf::PidGains::thesis_simulation(), max_velocity);
  sensing::SensorModel s = sensor(noise_variance_N2, window);
  const ForceReferenceProfile reference = step_reference(3.0);
  ForceRunMetrics metrics;
  ThesisRun r;
  r.outcome =
      run_linear_plant(thesis_arx(), controller, s, reference, {3.0, 20.0, {}}, kDt_s, {}, metrics);
  r.summary =
      summarise_force_run(metrics.trace, reference.steps(), 3.0 * std::sqrt(noise_variance_N2));
  const analysis::StepMetrics& m = r.summary.steps.at(0).on_true;
  std::printf(
      "thesis ARX + PID preset, |u| <= %g, noise %g N^2, MA %d: %s; rise 10-90 %.3f s, 5-95 "
      "%.3f s, overshoot %.2f %%, settling 5 %% %.3f s, 2 %% %.3f s, ss error %.4f N, peak %.3f "
      "N, final %.4f N\n",
      max_velocity, noise_variance_N2, window, r.outcome.message.c_str(), m.rise_time_10_90_s,
      m.rise_time_5_95_s, m.overshoot_percent, m.settling_time_5_s, m.settling_time_2_s,
      m.steady_state_error, r.summary.steps[0].peak_true_N, metrics.trace.true_N.back());
  return r;
}

TEST(LinearPlantRun, ThesisArxWithSimulationPidPreset) {
  // The ARX input is in the identification's unit (not stated in the thesis), so the preset runs
  // without a meaningful velocity limit, as in its Simulink model.
  const ThesisRun r = run_thesis_pid(1e6, 0.0, 1);
  ASSERT_FALSE(r.outcome.force_limit_hit) << r.outcome.message;
  const analysis::StepMetrics& m = r.summary.steps.at(0).on_true;
  EXPECT_LE(m.settling_time_2_s, 3.0);
  EXPECT_NEAR(m.steady_state_value, kStep_N, 0.02 * kStep_N);
  // For the report: the schema's velocity limits and the thesis's noise and filter.
  run_thesis_pid(1.0, 0.0, 1);
  run_thesis_pid(0.05, 0.0, 1);
  run_thesis_pid(1e6, sensing::kThesisNoiseVarianceN2, 1);
  run_thesis_pid(1e6, sensing::kThesisNoiseVarianceN2, 5);
}

}  // namespace
}  // namespace testbed::tasks
