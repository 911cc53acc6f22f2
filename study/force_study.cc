#include "study/force_study.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <tuple>
#include <utility>

#include "report/csv_table.h"
#include "report/force_study.h"
#include "report/identification_plots.h"
#include "sensing/polynomial_calibration.h"
#include "sysid/closed_loop_identification.h"

namespace testbed::study {

using namespace runner;  // the exit codes

namespace fs = std::filesystem;

namespace {

struct StudyRun {
  std::string label;
  std::string folder;
  std::string scenario;  // file name in scenarios_dir
  std::vector<std::string> overrides;
  std::optional<int64_t> seed;  // empty: the scenario's
};

// The identified model's B/A in the form of force_controller.lqg.model / mpc.model (type arx): a =
// [a1..an], b = [b1..bm] with b_j multiplying u(k - j), i.e. the thesis's B shifted by its delay
// nk.
std::vector<std::string> arx_model_overrides(const sysid::PolynomialModel& model) {
  if (model.nk() < 1) {
    throw std::runtime_error(fmt::format(
        "the identified ARX model {} has direct feed-through (nk = 0): no controller design",
        model.orders().to_string()));
  }
  std::vector<double> a(model.a().data() + 1, model.a().data() + model.a().size());
  std::vector<double> b(static_cast<size_t>(model.nk() - 1), 0.0);
  b.insert(b.end(), model.b().data(), model.b().data() + model.b().size());
  const auto list = [](const std::vector<double>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{:.17g}", i ? ", " : "", v[i]);
    return s + "]";
  };
  std::vector<std::string> o;
  for (const char* c : {"lqg", "mpc"}) {
    o.push_back(fmt::format("force_controller.{}.model.type=arx", c));
    o.push_back(fmt::format("force_controller.{}.model.a={}", c, list(a)));
    o.push_back(fmt::format("force_controller.{}.model.b={}", c, list(b)));
  }
  return o;
}

// Two columns of a force run's log over its force_control phase (3).
std::pair<std::vector<double>, std::vector<double>> force_control_rows(const report::CsvTable& log,
                                                                       const std::string& a,
                                                                       const std::string& b) {
  const std::vector<double>& phase = log.column("phase");
  const std::vector<double>& a_all = log.column(a);
  const std::vector<double>& b_all = log.column(b);
  std::pair<std::vector<double>, std::vector<double>> out;
  for (size_t k = 0; k < log.rows(); ++k) {
    if (phase[k] == 3.0) {
      out.first.push_back(a_all[k]);
      out.second.push_back(b_all[k]);
    }
  }
  return out;
}

// Thesis 3.5 on the same record: the wrist sensor's readings (raw, as the sensor reports them)
// fitted by least squares to the plate's load cell as the reference scale (its true reading: an
// ideal scale), first degree as the thesis fitted its Arduino sensor. The fitted slope is the
// inverse of the sensor's gain error; the offset holds its bias and the probe's weight.
void write_calibration(const report::CsvTable& log, const fs::path& dir,
                       const std::function<void(const std::string&)>& say) {
  const auto [raw, reference] = force_control_rows(log, "wrist_force_z_N", "plate_force_true_N");
  const sensing::PolynomialCalibration fit = sensing::PolynomialCalibration::fit(raw, reference, 1);
  const Eigen::VectorXd c = fit.power_coefficients();
  const nlohmann::json j{{"sensor", "wrist"},
                         {"reference", "plate load cell (true reading)"},
                         {"degree", 1},
                         {"samples", raw.size()},
                         {"offset_N", c[0]},
                         {"slope", c[1]},
                         {"sensor_gain_estimate", 1.0 / c[1]},
                         {"residual_rms_N", fit.fit_residual_rms_n()}};
  std::ofstream(dir / "calibration.json") << j.dump(2) << "\n";
  std::ofstream(dir / "summary.md", std::ios::app) << fmt::format(
      "\n## Calibration (thesis 3.5)\n\nThe wrist sensor's readings against the plate's "
      "load cell as the reference, {} samples, first degree: force = {:.4f} + {:.5f} "
      "reading (the sensor's gain {:.4f}), residual {:.4f} N RMS.\n",
      raw.size(), c[0], c[1], 1.0 / c[1], fit.fit_residual_rms_n());
  say(fmt::format("calibration: wrist = {:.4f} x true force + offset (residual {:.4f} N RMS)",
                  1.0 / c[1], fit.fit_residual_rms_n()));
}

// The caller's hooks with the empty ones filled in.
struct Hooks {
  std::function<void(const std::string&)> say, error;
  std::function<void(const fs::path&)> wrote;
  std::function<int(const RunRequest&)> run;
};

Hooks hooks_of(const ForceStudyObserver& o) {
  Hooks h{o.progress, o.error, o.wrote, o.run};
  if (!h.say) h.say = [](const std::string&) {};
  if (!h.error) h.error = [](const std::string&) {};
  if (!h.wrote) h.wrote = [](const fs::path&) {};
  if (!h.run) {
    h.run = [error = h.error](const RunRequest& r) {
      const RunResult result = run_scenario(r);
      if (!result.error.empty()) error(result.error);
      return result.exit_code;
    };
  }
  return h;
}

int run_one(const ForceStudyRequest& request, const StudyRun& run, const fs::path& runs_dir,
            const Hooks& hooks) {
  RunRequest r;
  r.scenario_file = request.scenarios_dir / run.scenario;
  r.overrides = run.overrides;
  r.out_dir = (runs_dir / run.folder).string();
  r.no_render = true;
  r.seed = run.seed;
  hooks.say(fmt::format("== {} ({}{}{})", run.label, run.scenario, run.overrides.empty() ? "" : " ",
                        fmt::join(run.overrides, " ")));
  return hooks.run(r);
}

}  // namespace

int run_force_study(const ForceStudyRequest& request, const ForceStudyObserver& observer) {
  const Hooks hooks = hooks_of(observer);
  const auto wall_start = std::chrono::steady_clock::now();
  const fs::path runs_dir = request.out_dir / "runs";
  const fs::path ident_dir = request.out_dir / "identification";
  try {
    fs::create_directories(runs_dir);
  } catch (const std::exception& e) {
    hooks.error(fmt::format("{}: {}", request.out_dir.string(), e.what()));
    return kExitBadInput;
  }

  // 1. Identification experiment and order search.
  const StudyRun sysid_run{
      "identification experiment", "sysid_random_steps", "irb120_sysid.yaml", {}, {}};
  if (const int rc = run_one(request, sysid_run, runs_dir, hooks); rc != kExitOk) {
    hooks.error(fmt::format("the identification experiment ended with exit code {}", rc));
    return rc;
  }
  std::vector<std::string> arx_overrides;
  try {
    const report::CsvTable log = report::CsvTable::read(runs_dir / sysid_run.folder / "log.csv");
    const auto [u, y] = force_control_rows(log, "velocity_cmd_m_s", "force_measured_N");
    const Eigen::VectorXd U =
        Eigen::Map<const Eigen::VectorXd>(u.data(), static_cast<Eigen::Index>(u.size()));
    const Eigen::VectorXd Y =
        Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
    const double ts = log.column("t_s")[1] - log.column("t_s")[0];
    const auto t0 = std::chrono::steady_clock::now();
    const sysid::IdentificationReport ident = sysid::identify_force_loop(U, Y, ts);
    const double search_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report::write_identification_outputs(ident, U, Y, ts, ident_dir);
    // The chosen model (residual tests, then fit): its deterministic part B/A is the design
    // model; the noise model C only shapes the estimator, which has its own noise weights.
    const sysid::FamilyIdentification& best =
        ident.families[static_cast<size_t>(ident.best_family)];
    arx_overrides = arx_model_overrides(best.model);
    hooks.say(
        fmt::format("identification: {} samples, {} {} validation fit {:.1f} %, search {:.2f} s",
                    u.size(), sysid::to_string(best.family), best.model.orders().to_string(),
                    best.validation_fit.simulation_percent, search_s));
    write_calibration(log, ident_dir, hooks.say);
  } catch (const std::exception& e) {
    hooks.error(fmt::format("identification: {}", e.what()));
    return kExitHardwareFault;
  }
  const auto with_arx = [&](std::vector<std::string> o) {
    o.insert(o.end(), arx_overrides.begin(), arx_overrides.end());
    return o;
  };

  // 2-3. The experiments.
  struct Group {
    std::string title;
    std::vector<StudyRun> runs;
  };
  const std::vector<std::pair<std::string, std::string>> controllers = {
      {"PID", "pid"},
      {"Adaptive impedance (RLS)", "impedance_rls"},
      {"LQG", "lqg"},
      {"MPC", "mpc"}};
  const auto group = [&](const std::string& title, const std::string& prefix,
                         const std::string& scenario, const std::vector<std::string>& extra,
                         bool identified_model) {
    Group g{title, {}};
    for (const auto& [label, type] : controllers) {
      std::vector<std::string> o{"force_controller.type=" + type};
      o.insert(o.end(), extra.begin(), extra.end());
      const bool model_based = type == "lqg" || type == "mpc";
      if (identified_model && model_based) {
        // As the thesis: designed on the model identified from the cell's own data ...
        g.runs.push_back({label + " (identified model)", prefix + type, scenario, with_arx(o), {}});
        // ... and, beside it, on the physical model of the scenario (contact + servo lag).
        g.runs.push_back(
            {label + " (physical model)", prefix + type + "_physical", scenario, o, {}});
      } else {
        g.runs.push_back({label, prefix + type, scenario, o, {}});
      }
    }
    return g;
  };
  std::vector<Group> groups;
  groups.push_back(group("Step 0 -> 5 N at 50 Hz (noise 0.01 N^2, 1-sample delay)", "step50_",
                         "irb120_force_step.yaml", {}, true));
  groups.push_back(group("Step 0 -> 5 N at 50 Hz, sensor noise off (the deterministic response)",
                         "step50_quiet_", "irb120_force_step.yaml",
                         {"world.sensors.plate.noise_variance_N2=0"}, false));
  groups.push_back(group("Step 0 -> 5 N at 250 Hz (ABB EGM rate)", "step250_",
                         "irb120_force_step_250hz.yaml", {}, false));
  groups.push_back(group("0.1 Hz square wave, 5 N amplitude, 50 Hz", "square50_",
                         "irb120_force_square.yaml", {}, false));
  groups.push_back(group("Soft contact: probe 550 N/m (series 535 N/m), same gains", "soft50_",
                         "irb120_force_step.yaml", {"world.tool.stiffness_N_m=550"}, false));
  groups.push_back(group("Stiff contact: probe 9000 N/m (series 6207 N/m), same gains", "stiff50_",
                         "irb120_force_step.yaml", {"world.tool.stiffness_N_m=9000"}, false));
  groups.push_back(
      group("As the thesis simulated: on its identified model (eq. 4.1), 50 Hz, noise "
            "0.01 N^2 (model units, not m/s)",
            "thesis_model_", "irb120_force_linear_model.yaml", {}, false));
  // The same steps with other seeds: the sensor noise differs, and with it the instant the
  // approach detects the surface, so the hand-over transient differs too. Tuned on seed 1, the
  // gains are judged on the spread.
  for (const auto& [rate, scenario, prefix] :
       {std::tuple{"50 Hz", "irb120_force_step.yaml", "seeds50_"},
        std::tuple{"250 Hz", "irb120_force_step_250hz.yaml", "seeds250_"}}) {
    Group g{fmt::format("Seed spread of the step at {} (seeds 1-5; the scenario's design models)",
                        rate),
            {}};
    for (const auto& [label, type] : controllers) {
      for (int seed = 1; seed <= 5; ++seed) {
        g.runs.push_back({fmt::format("{}, seed {}", label, seed),
                          fmt::format("{}{}_seed{}", prefix, type, seed),
                          scenario,
                          {"force_controller.type=" + type},
                          seed});
      }
    }
    groups.push_back(g);
  }
  // Safety stops are results here (an unstable gain on a stiffer surface), not study failures.
  for (const Group& g : groups) {
    for (const StudyRun& r : g.runs) {
      const int rc = run_one(request, r, runs_dir, hooks);
      if (rc != kExitOk && rc != kExitSafetyStop) {
        hooks.error(fmt::format("{} ended with exit code {}", r.folder, rc));
        return rc;
      }
    }
  }

  // 4. The report.
  report::ForceStudyInput input;
  input.title = "IRB120 force control: thesis Table 3.1 reproduced in the MuJoCo cell";
  for (const StudyRun& r : groups.front().runs) {
    input.controllers.push_back({r.label, runs_dir / r.folder});
  }
  for (size_t i = 1; i < groups.size(); ++i) {
    report::ForceStudyTable table{groups[i].title, {}};
    for (const StudyRun& r : groups[i].runs)
      table.entries.push_back({r.label, runs_dir / r.folder});
    input.extra_tables.push_back(table);
  }
  input.baseline = report::thesis_table_3_1();
  input.identification_dir = ident_dir;
  try {
    for (const fs::path& f : report::write_force_study(input, request.out_dir)) {
      hooks.wrote(f);
    }
  } catch (const std::exception& e) {
    hooks.error(fmt::format("study report: {}", e.what()));
    return kExitHardwareFault;
  }
  size_t runs = 1;
  for (const Group& g : groups) runs += g.runs.size();
  hooks.say(fmt::format(
      "force study: {} runs in {:.1f} s wall; open {}", runs,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(),
      (request.out_dir / "report.html").string()));
  return kExitOk;
}

}  // namespace testbed::study
