// `testbed force-study` end to end: one command runs the identification experiment, the order
// search and every controller run, and writes the table, the plots and the report. The
// identified model is checked against the cell's physics (its integrating gain against the
// probe and plate springs read off the MuJoCo model), not against the run's own numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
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

// A figure as published (docs/seed2-force-control.md), with the resolution it is
// printed to: "0.056" is 0.056 +- 0.001, "2.3" is 2.3 +- 0.1, "never" a settling that did not
// happen. The runs are deterministic (fixed seeds, a fixed physics step), so one unit of the
// last printed digit is the whole margin: a change that moves a published figure by more than
// its last digit fails here and must update the table it was published in.
struct Figure {
  double value;
  double resolution;
  bool never = false;
};

Figure fig(const std::string& printed) {
  if (printed == "never") return {0.0, 0.0, true};
  const size_t dot = printed.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
  return {std::stod(printed), std::pow(10.0, -decimals)};
}

void expect_figure(const nlohmann::json& value, const std::string& printed,
                   const std::string& what) {
  const Figure f = fig(printed);
  if (f.never) {
    EXPECT_TRUE(value.is_null()) << what << ": published as never, got " << value;
    return;
  }
  ASSERT_TRUE(value.is_number()) << what << ": published " << printed << ", got " << value;
  // 1e-9: settling times are sums of the sample time (0.21999999999997577 for 0.22).
  EXPECT_NEAR(value.get<double>(), f.value, f.resolution + 1e-9) << what;
}

// One row of a step table: rise 10-90, rise 5-95, overshoot, settling 5 % and 2 % (true force).
struct StepRow {
  const char* run;
  const char *rise_10_90, *rise_5_95, *overshoot, *settling_5, *settling_2;
};

void expect_step_row(const std::filesystem::path& runs, const StepRow& row) {
  const nlohmann::json s = read_json(runs / row.run / "metrics.json")["force_control"]["step"];
  const std::string r = row.run;
  expect_figure(s["rise_time_10_90_s"], row.rise_10_90, r + " rise 10-90");
  expect_figure(s["rise_time_5_95_s"], row.rise_5_95, r + " rise 5-95");
  expect_figure(s["overshoot_percent"], row.overshoot, r + " overshoot");
  expect_figure(s["settling_time_5_s"], row.settling_5, r + " settling 5 %");
  expect_figure(s["settling_time_2_s"], row.settling_2, r + " settling 2 %");
}

// A published range "lo-hi" over seeds 1-5: the smallest and the largest of the five runs.
void expect_seed_range(const std::filesystem::path& runs, const std::string& prefix,
                       const char* key, const char* lo, const char* hi) {
  double mn = INFINITY, mx = -INFINITY;
  for (int seed = 1; seed <= 5; ++seed) {
    const nlohmann::json s = read_json(runs / (prefix + "_seed" + std::to_string(seed)) /
                                       "metrics.json")["force_control"]["step"];
    mn = std::min(mn, s[key].get<double>());
    mx = std::max(mx, s[key].get<double>());
  }
  expect_figure(mn, lo, prefix + " " + key + " over seeds, smallest");
  expect_figure(mx, hi, prefix + " " + key + " over seeds, largest");
}

// The study's figures as docs/seed2-force-control.md publishes them (its tables are written by
// `make results`; tests/results checks them against the runs too). A change that moves one
// updates both: the published page through `make results`, this table by hand.
[[maybe_unused]] void expect_published_figures(const std::filesystem::path& dir) {
  const std::filesystem::path runs = dir / "runs";
  // Thesis Table 3.1 in the MuJoCo cell (50 Hz, noise 0.01 N^2, seed 1).
  for (const StepRow& row : {
           StepRow{"step50_pid", "0.056", "0.204", "2.3", "0.20", "0.22"},
           StepRow{"step50_impedance_rls", "0.209", "0.258", "1.9", "0.24", "0.32"},
           StepRow{"step50_lqg", "0.052", "0.058", "10.2", "0.54", "0.84"},
           StepRow{"step50_lqg_physical", "0.044", "0.050", "5.6", "0.14", "0.18"},
           StepRow{"step50_mpc", "0.059", "0.075", "2.1", "0.08", "0.30"},
           StepRow{"step50_mpc_physical", "0.056", "0.072", "3.0", "0.22", "0.32"},
       }) {
    expect_step_row(runs, row);
  }
  for (const auto& [run, ess, peak] :
       std::vector<std::tuple<const char*, const char*, const char*>>{
           {"step50_pid", "-0.002", "5.12"},
           {"step50_impedance_rls", "0.000", "5.10"},
           {"step50_lqg", "0.005", "5.51"},
           {"step50_lqg_physical", "-0.042", "5.28"},
           {"step50_mpc", "0.004", "5.11"},
           {"step50_mpc_physical", "0.004", "5.15"}}) {
    const nlohmann::json s = read_json(runs / run / "metrics.json")["force_control"]["step"];
    expect_figure(s["steady_state_error_N"], ess, std::string(run) + " steady-state error");
    expect_figure(s["peak_force_N"], peak, std::string(run) + " peak");
  }
  // Noise off, the same gains.
  for (const StepRow& row : {
           StepRow{"step50_quiet_pid", "0.059", "0.183", "0.1", "0.20", "0.30"},
           StepRow{"step50_quiet_impedance_rls", "0.184", "0.253", "0.0", "0.26", "0.36"},
           StepRow{"step50_quiet_lqg", "0.045", "0.051", "5.2", "0.06", "0.18"},
           StepRow{"step50_quiet_mpc", "0.057", "0.237", "0.4", "0.24", "0.32"},
       }) {
    expect_step_row(runs, row);
  }
  // At 250 Hz, gains tuned for it (seed 1).
  for (const StepRow& row : {
           StepRow{"step250_pid", "0.086", "0.117", "2.1", "0.108", "0.128"},
           StepRow{"step250_impedance_rls", "0.075", "0.117", "1.9", "0.088", "0.132"},
           StepRow{"step250_lqg", "0.045", "0.048", "1.9", "0.128", "0.168"},
           StepRow{"step250_mpc", "0.071", "0.079", "2.0", "0.148", "0.172"},
       }) {
    expect_step_row(runs, row);
  }
  // Spread over seeds 1-5: rise 10-90, overshoot, settling 2 %.
  struct Spread {
    const char* prefix;
    const char *rise_lo, *rise_hi, *os_lo, *os_hi, *ts2_lo, *ts2_hi;
  };
  for (const Spread& s : {
           Spread{"seeds50_pid", "0.056", "0.072", "2.3", "3.2", "0.20", "0.22"},
           Spread{"seeds50_impedance_rls", "0.090", "0.209", "1.8", "2.6", "0.22", "0.32"},
           Spread{"seeds50_lqg", "0.038", "0.045", "5.1", "10.1", "0.16", "0.30"},
           Spread{"seeds50_mpc", "0.052", "0.058", "2.7", "3.8", "0.28", "0.32"},
           Spread{"seeds250_pid", "0.082", "0.086", "1.8", "2.4", "0.12", "0.15"},
           Spread{"seeds250_impedance_rls", "0.065", "0.091", "1.1", "2.4", "0.12", "0.16"},
           Spread{"seeds250_lqg", "0.041", "0.045", "1.6", "2.3", "0.14", "0.16"},
           Spread{"seeds250_mpc", "0.068", "0.071", "1.5", "2.8", "0.16", "0.20"},
       }) {
    expect_seed_range(runs, s.prefix, "rise_time_10_90_s", s.rise_lo, s.rise_hi);
    expect_seed_range(runs, s.prefix, "overshoot_percent", s.os_lo, s.os_hi);
    expect_seed_range(runs, s.prefix, "settling_time_2_s", s.ts2_lo, s.ts2_hi);
  }
  // The RLS stiffness error of each seed, 50 Hz then 250 Hz.
  const char* rls_error[2][5] = {{"2.6", "-1.1", "-1.3", "0.0", "-3.3"},
                                 {"2.2", "-1.0", "1.4", "-0.9", "0.4"}};
  for (int r = 0; r < 2; ++r) {
    for (int seed = 1; seed <= 5; ++seed) {
      const std::string run = std::string(r == 0 ? "seeds50" : "seeds250") + "_impedance_rls_seed" +
                              std::to_string(seed);
      expect_figure(
          read_json(runs / run / "metrics.json")["force_control"]["rls"]["stiffness_error_percent"],
          rls_error[r][seed - 1], run + " RLS stiffness error");
    }
  }
  // Surfaces of other stiffness, same gains: rise / overshoot / settling 2 % (and peak).
  struct SpanRow {
    const char *run, *rise, *overshoot, *settling_2, *peak;
  };
  for (const SpanRow& row : {
           SpanRow{"soft50_pid", "0.51", "1.1", "0.80", nullptr},
           SpanRow{"soft50_impedance_rls", "0.17", "2.0", "0.30", nullptr},
           SpanRow{"soft50_lqg", "1.45", "13", "never", nullptr},
           SpanRow{"soft50_mpc", "0.32", "16", "1.22", nullptr},
           SpanRow{"stiff50_pid", "0.009", "209", "never", "15.5"},
           SpanRow{"stiff50_impedance_rls", "0.17", "1.7", "0.30", nullptr},
           SpanRow{"stiff50_lqg", "0.004", "184", "2.34", "14.2"},
           SpanRow{"stiff50_mpc", "0.010", "250", "never", "17.5"},
       }) {
    const nlohmann::json s = read_json(runs / row.run / "metrics.json")["force_control"]["step"];
    const std::string r = row.run;
    expect_figure(s["rise_time_10_90_s"], row.rise, r + " rise 10-90");
    expect_figure(s["overshoot_percent"], row.overshoot, r + " overshoot");
    expect_figure(s["settling_time_2_s"], row.settling_2, r + " settling 2 %");
    if (row.peak) expect_figure(s["peak_force_N"], row.peak, r + " peak");
  }
  // "LQG ... not within 5 % in 3 s" on the soft surface.
  expect_figure(
      read_json(runs / "soft50_lqg/metrics.json")["force_control"]["step"]["settling_time_5_s"],
      "never", "soft50_lqg settling 5 %");
  expect_figure(
      read_json(
          runs /
          "soft50_impedance_rls/metrics.json")["force_control"]["rls"]["stiffness_error_percent"],
      "-2.3", "soft RLS stiffness error");
  expect_figure(
      read_json(
          runs /
          "stiff50_impedance_rls/metrics.json")["force_control"]["rls"]["stiffness_error_percent"],
      "-7.2", "stiff RLS stiffness error");
  // As the thesis simulated (its eq. 4.1 as the plant): rise, overshoot, settling 5 / 2 %.
  const nlohmann::json thesis =
      read_json(runs / "thesis_model_pid/metrics.json")["force_control"]["step"];
  expect_figure(thesis["rise_time_10_90_s"], "0.133", "thesis model PID rise 10-90");
  expect_figure(thesis["overshoot_percent"], "3.3", "thesis model PID overshoot");
  expect_figure(thesis["settling_time_5_s"], "0.20", "thesis model PID settling 5 %");
  expect_figure(thesis["settling_time_2_s"], "0.22", "thesis model PID settling 2 %");
  // Identification: the chosen orders and fits on validation (free run, one step ahead).
  const nlohmann::json ident = read_json(dir / "identification/identification.json");
  EXPECT_EQ(ident["best_family"], "ARMAX");
  for (const auto& [family, orders, free_run, one_step] :
       std::vector<std::tuple<const char*, std::vector<int>, const char*, const char*>>{
           {"ARX", {4, 1, 0, 1}, "27", "86"}, {"ARMAX", {5, 3, 1, 2}, "94", "94"}}) {
    bool found = false;
    for (const nlohmann::json& f : ident["families"]) {
      if (f["family"] != family) continue;
      found = true;
      const nlohmann::json& o = f["orders"];
      EXPECT_EQ((std::vector<int>{o["na"], o["nb"], o["nc"], o["nk"]}), orders) << family;
      expect_figure(f["validation_fit"]["simulation_percent"], free_run,
                    std::string(family) + " free-run fit");
      expect_figure(f["validation_fit"]["one_step_percent"], one_step,
                    std::string(family) + " one-step fit");
      if (std::string(family) == "ARMAX") {
        // "integrates velocity into force at 0.0342 N per sample per mm/s"
        expect_figure(ramp_slope(f, 1e-3), "0.0340", "ARMAX gain per sample per mm/s");
      }
    }
    EXPECT_TRUE(found) << family;
  }
  // Calibration of the wrist sensor against the plate: gain, offset, residual.
  const nlohmann::json cal = read_json(dir / "identification/calibration.json");
  expect_figure(cal["sensor_gain_estimate"], "1.0833", "calibration gain");
  expect_figure(cal["offset_N"], "0.324", "calibration offset");
  expect_figure(cal["residual_rms_N"], "0.099", "calibration residual");
  // MPC at 250 Hz: QPs that hit the iteration cap, of 750 cycles.
  const nlohmann::json mpc250 = read_json(runs / "step250_mpc/metrics.json")["force_control"];
  EXPECT_EQ(mpc250["solve_time_us"]["updates"].get<int>(), 750);
  EXPECT_EQ(mpc250["qp_not_converged_cycles"].get<int>(), 4);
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

  // The published figures are those of the ordinary build; the sanitizer build (-O1, other
  // code) checks the study's behaviour above but not its last printed digits.
#if !defined(__SANITIZE_ADDRESS__)
  expect_published_figures(dir);
#endif
}

}  // namespace
}  // namespace testbed::app_test
