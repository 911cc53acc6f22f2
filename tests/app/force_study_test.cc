// `testbed force-study` end to end: one command runs the identification experiment, the order
// search and every controller run, and writes the table, the plots and the report. The
// identified model is checked against the cell's physics (its integrating gain against the
// probe and plate springs read off the MuJoCo model), not against the run's own numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/world.h"
#include "tests/app/run_helpers.h"

namespace testbed::app_test {
namespace {

namespace fs = std::filesystem;

double series_stiffness_from_model() {
  const sim::World world(fs::path(TESTBED_SOURCE_DIR) / "models/irb120_fingerprint.xml");
  const double k_probe = world.model()->jnt_stiffness[world.id(mjOBJ_JOINT, "probe_rubber")];
  const double k_plate = world.model()->jnt_stiffness[world.id(mjOBJ_JOINT, "plate_load_cell")];
  return 1.0 / (1.0 / k_probe + 1.0 / k_plate);
}

// Slope (N per sample) of the model's response to a constant input u, after its transient: for
// a loop that integrates velocity into force it is K dt u.
double ramp_slope(const nlohmann::json& family, double u) {
  const std::vector<double> a = family["a"], b = family["b"];
  const int nk = family["orders"]["nk"];
  const int n = 400;
  std::vector<double> y(n, 0.0);
  for (int k = 0; k < n; ++k) {
    double acc = 0.0;
    for (size_t j = 0; j < b.size(); ++j) {
      if (k - nk - static_cast<int>(j) >= 0) acc += b[j] * u;
    }
    for (size_t i = 1; i < a.size(); ++i) {
      if (k - static_cast<int>(i) >= 0) acc -= a[i] * y[static_cast<size_t>(k) - i];
    }
    y[static_cast<size_t>(k)] = acc;
  }
  return (y[n - 1] - y[n - 51]) / 50.0;
}

TEST(ForceStudy, OneCommandIdentifiesRunsEveryControllerAndReports) {
  const fs::path dir = out_dir("force_study");
  const RunResult r = run_testbed("force-study --scenarios " + std::string(TESTBED_SOURCE_DIR) +
                                  "/scenarios --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;

  for (const char* f :
       {"report.html", "force_table.md", "force_table.csv", "step_overlay.png",
        "rls_convergence.png", "identification/identification.json", "identification/summary.md",
        "identification/validation.png", "identification/residuals.png"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const std::string table = read_file(dir / "force_table.md");
  for (const char* row :
       {"| PID |", "| Adaptive impedance (RLS) |", "| LQG |", "| MPC |", "thesis Table 3.1"}) {
    EXPECT_NE(table.find(row), std::string::npos) << row;
  }

  // The identified loop integrates velocity into force with the contact's stiffness: slope
  // K dt u, K the probe and plate springs in series (the arm's servo compliance, also in
  // series, lowers it by a few per cent).
  const nlohmann::json ident = read_json(dir / "identification/identification.json");
  const double dt_s = ident["sample_time_s"];
  const double k_N_m = series_stiffness_from_model();
  for (const nlohmann::json& family : ident["families"]) {
    if (family["family"] != ident["best_family"]) continue;
    EXPECT_GT(family["validation_fit"]["one_step_percent"].get<double>(), 90.0);
    EXPECT_GE(family["orders"]["nk"].get<int>(), 1);  // the loop has a delay
    const double u = 1e-3;
    EXPECT_NEAR(ramp_slope(family, u), k_N_m * dt_s * u, 0.10 * k_N_m * dt_s * u);
  }

  // The wrist sensor of the identification run is miscalibrated on purpose
  // (scenarios/irb120_sysid.yaml: gain 1.08, bias 0.3 N); fitted against the plate as the
  // reference, the gain comes back, and the offset is the probe's weight (it hangs below the
  // sensor, from the model's bodies) less the bias seen through the gain.
  const nlohmann::json cal = read_json(dir / "identification/calibration.json");
  EXPECT_NEAR(cal["sensor_gain_estimate"].get<double>(), 1.08, 0.01 * 1.08);
  const sim::World world(fs::path(TESTBED_SOURCE_DIR) / "models/irb120_fingerprint.xml");
  const double probe_weight_N = (world.model()->body_mass[world.id(mjOBJ_BODY, "probe_holder")] +
                                 world.model()->body_mass[world.id(mjOBJ_BODY, "probe_tip")]) *
                                -world.model()->opt.gravity[2];
  EXPECT_NEAR(cal["offset_N"].get<double>(), probe_weight_N - 0.3 / 1.08, 0.03);
  EXPECT_LT(cal["residual_rms_N"].get<double>(), 0.15);  // the sensor's noise is 0.1 N

  // Every controller holds 5 N at the end of the 50 Hz step, and the RLS estimate is the
  // series stiffness within 5 %.
  for (const char* c : {"pid", "impedance_rls", "lqg", "mpc"}) {
    const nlohmann::json m =
        read_json(dir / "runs" / (std::string("step50_") + c) / "metrics.json");
    EXPECT_EQ(m["outcome"]["status"], "completed") << c;
    EXPECT_NEAR(m["force_control"]["step"]["steady_state_error_N"].get<double>(), 0.0, 0.1) << c;
  }
  const nlohmann::json rls = read_json(dir / "runs/step50_impedance_rls/metrics.json");
  EXPECT_NEAR(rls["force_control"]["rls"]["stiffness_estimate_N_m"].get<double>(), k_N_m,
              0.05 * k_N_m);
}

}  // namespace
}  // namespace testbed::app_test
