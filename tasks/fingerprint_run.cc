#include "tasks/fingerprint_run.h"

#include <fmt/format.h>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>

#include "analysis/statistics.h"
#include "outputs/paper_image.h"
#include "outputs/write_error.h"
#include "scenario/scenario_error.h"
#include "sensing/fingerprint_quality.h"
#include "tasks/fingerprint_task.h"
#include "tasks/force_controller_factory.h"
#include "tasks/pose_task_metrics.h"
#include "tasks/tracker_factory.h"

namespace testbed::tasks {

namespace fs = std::filesystem;
using scenario::ScenarioError;

namespace {

using Stats = analysis::Summary;
constexpr auto stats_of = analysis::summary_of;

nlohmann::json stats_json(const std::vector<double>& error_N, const std::vector<double>& ref_N) {
  std::vector<double> percent(error_N.size());
  for (size_t i = 0; i < error_N.size(); ++i) percent[i] = 100.0 * error_N[i] / ref_N[i];
  const Stats n = stats_of(error_N), p = stats_of(percent);
  return {{"samples", n.n},
          {"mean_N", n.mean},
          {"mean_abs_N", n.mean_abs},
          {"std_N", n.stddev},
          {"max_abs_N", n.max_abs},
          {"mean_percent", p.mean},
          {"mean_abs_percent", p.mean_abs},
          {"std_percent", p.stddev},
          {"max_abs_percent", p.max_abs}};
}

// Pearson's correlation; NaN for fewer than 3 points or no spread.
double correlation(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 3) return std::nan("");
  const Stats sx = stats_of(x), sy = stats_of(y);
  if (sx.stddev <= 0.0 || sy.stddev <= 0.0) return std::nan("");
  double c = 0.0;
  for (size_t i = 0; i < x.size(); ++i) c += (x[i] - sx.mean) * (y[i] - sy.mean);
  return c / static_cast<double>(x.size()) / (sx.stddev * sy.stddev);
}

sensing::FingerprintFrame frame_of(const hal::FingerprintImage& image) {
  return {image.width_px, image.height_px, image.pixel_pitch_m * 1e3, image.grey};
}

void check_fingerprint_task(const scenario::LoadedScenario& loaded,
                            const std::function<double()>&) {
  const scenario::Scenario& s = loaded.scenario;
  const auto& src = loaded.sources;
  const scenario::FingerprintTaskConfig& f = s.task.fingerprint;
  if (s.cell != "irb120_fingerprint") {
    throw ScenarioError(
        src.where("task.type"), "task.type",
        "fingerprint_program is the IRB120 bench's task (cell: irb120_fingerprint)");
  }
  if (f.force_N >= s.safety.max_tool_force_N) {
    throw ScenarioError(src.where("task.fingerprint.force_N"), "task.fingerprint.force_N",
                        fmt::format("{} N is not below the force limit safety.max_tool_force_N = "
                                    "{} N",
                                    f.force_N, s.safety.max_tool_force_N));
  }
  if (f.tare_s * s.control.rate_hz < 2.0 - 1e-9) {
    throw ScenarioError(
        src.where("task.fingerprint.tare_s"), "task.fingerprint.tare_s",
        fmt::format("{} s is less than two control periods at {} Hz", f.tare_s, s.control.rate_hz));
  }
  for (size_t i = 0; i < f.bench.size(); ++i) {
    const std::string key = fmt::format("task.fingerprint.bench[{}].name", i);
    if (f.bench[i].name.empty()) throw ScenarioError(src.where(key), key, "a sensor needs a name");
    for (size_t j = 0; j < i; ++j) {
      if (f.bench[j].name == f.bench[i].name) {
        throw ScenarioError(src.where(key), key,
                            fmt::format("'{}' is on the bench twice", f.bench[i].name));
      }
    }
  }
  try {
    make_force_controller(s.force_controller, s.control.period_s());
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(src.where("force_controller"), "force_controller", e.what());
  }
}

// In sim the bench the robot side is told must be the model's: each sensor's site fp_<name>
// within 1 mm of its window_center_m.
void check_bench_against_model(const TaskSetup& setup) {
  if (!setup.model_site_in_base) return;
  const auto& src = setup.loaded.sources;
  const auto& bench = setup.scenario().task.fingerprint.bench;
  for (size_t i = 0; i < bench.size(); ++i) {
    const std::string key = fmt::format("task.fingerprint.bench[{}]", i);
    const std::string site = "fp_" + bench[i].name;
    const std::optional<Eigen::Vector3d> p_site = setup.model_site_in_base(site);
    if (!p_site) {
      throw ScenarioError(
          src.where(key), key + ".name",
          fmt::format("the model has no sensor '{}' (site {})", bench[i].name, site));
    }
    const Eigen::Vector3d& p_model = *p_site;
    const Eigen::Vector3d p(bench[i].window_center_m[0], bench[i].window_center_m[1],
                            bench[i].window_center_m[2]);
    if ((p - p_model).norm() > 1e-3) {
      throw ScenarioError(
          src.where(key + ".window_center_m"), key + ".window_center_m",
          fmt::format("[{:.4f}, {:.4f}, {:.4f}] m is not where the model's {} is "
                      "([{:.4f}, {:.4f}, {:.4f}] m in the base frame)",
                      p.x(), p.y(), p.z(), bench[i].name, p_model.x(), p_model.y(), p_model.z()));
    }
  }
}

std::vector<std::string> bench_sensors(const scenario::Scenario& s) {
  std::vector<std::string> names;
  for (const scenario::BenchSensorConfig& b : s.task.fingerprint.bench) names.push_back(b.name);
  return names;
}

TaskPlan plan_program(const TaskSetup& setup) {
  try {
    check_bench_against_model(setup);
    TaskPlan plan;
    plan.program = std::make_shared<const CompiledProgram>(
        compile_program(setup.loaded, setup.robot, setup.tool, setup.home_q_rad));
    plan.files = {"captures.csv", "captures/"};
    return plan;
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(setup.loaded.sources.where("task.type"), "task.type", e.what());
  }
}

std::string describe_program(const scenario::Scenario& s, const TaskPlan& plan) {
  return fmt::format(
      "{} cell, fingerprint_program: {} phases, {} presses, {} captures, {} N, force limit {} N",
      s.cell, plan.program->phases.size(), plan.program->presses, plan.program->captures_expected,
      s.task.fingerprint.force_N, s.safety.max_tool_force_N);
}

TaskResult run_program(TaskRun& run) {
  const scenario::Scenario& s = run.setup.scenario();
  const RunOptions& options = run.options;
  const fs::path& out_dir = run.out_dir;
  const TaskSetup& setup = run.setup;
  const scenario::FingerprintTaskConfig& f = s.task.fingerprint;
  const double dt = s.control.period_s();
  FingerprintTaskSettings settings{f, *run.plan.program, f.sensor, {}};
  // Every capture goes to disk as it is taken, with its row (flushed): a watcher (the console)
  // shows it while the program goes on, and a run that crashes keeps what it captured. A PNG of
  // a sensor's few thousand pixels takes well under a millisecond, and the press holds still
  // while a capture is taken anyway.
  fs::create_directories(out_dir / "captures");
  std::ofstream csv(out_dir / "captures.csv");
  csv << "index,sensor,press,step,t_s,force_ref_N,force_measured_N,force_true_N,tip_x_m,tip_y_m,"
         "tip_z_m,tip_roll_rad,tip_pitch_rad,tip_yaw_rad,contact_area_mm2,sharpness,file\n";
  csv.flush();
  std::map<int, sensing::FingerprintQuality> quality_of;
  TaskResult result;
  const auto write_capture = [&](const FingerprintCaptureRecord& c) {
    const std::string file = fmt::format("captures/capture_{:03d}_{}.png", c.index, c.sensor);
    const hal::FingerprintImage& im = c.image;
    cv::Mat mat(im.height_px, im.width_px, CV_8UC1, const_cast<std::uint8_t*>(im.grey.data()));
    outputs::write_png(out_dir / file, mat.clone());
    const sensing::FingerprintQuality q = sensing::measure_quality(frame_of(im));
    quality_of[c.index] = q;
    csv << fmt::format(
        "{},{},{},{},{:.6f},{:.6g},{:.6g},{:.6g},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},"
        "{:.6f},{:.4f},{:.6g},{}\n",
        c.index, c.sensor, c.press, c.step, c.t_s, c.reference_N, c.measured_N, c.true_N,
        c.p_base_tip_m.x(), c.p_base_tip_m.y(), c.p_base_tip_m.z(), c.rpy_base_tip_rad.x(),
        c.rpy_base_tip_rad.y(), c.rpy_base_tip_rad.z(), q.contact_area_mm2, q.sharpness, file);
    csv.flush();
    if (!csv)
      throw outputs::WriteError(
          fmt::format("{}: write failed", (out_dir / "captures.csv").string()));
  };
  settings.on_capture = write_capture;
  FingerprintTruth truth;
  if (run.truth.fingerprint_contact_N) {
    const std::vector<BenchSensor> bench = run.plan.program->bench;
    truth.contact_force_N = [contact_N = run.truth.fingerprint_contact_N, bench](int sensor) {
      return sensor < 0 ? 0.0 : contact_N(bench[static_cast<size_t>(sensor)].name);
    };
  }
  const SafetyMonitor safety(s.safety, setup.robot, -1e9, s.tool.travel_m);
  FingerprintRunMetrics m;
  const std::unique_ptr<CyclePlan> plan = make_fingerprint_plan(
      setup.robot, setup.tool, make_pose_tracker(s, setup.robot, setup.tool),
      make_force_controller(s.force_controller, dt), settings, truth, options.duration_cap_s, m);
  LoopStats loop;
  try {
    result.outcome =
        run_plan(run.rig, setup.robot, setup.tool.X_tool0_tip, safety, *plan, options, loop);
  } catch (const outputs::WriteError& e) {
    run.rig.stop();  // a capture could not be written: the safe stop, then the I/O error
    result.outcome = {
        RunStatus::io_error, std::string("output: ") + e.what(), run.rig.clock().time_s(), {}};
  } catch (const std::exception& e) {
    run.rig.stop();
    result.outcome = {RunStatus::hardware_fault, e.what(), run.rig.clock().time_s(), {}};
  }

  result.run.cycles = m.cycles;
  result.run.t_end_s = result.outcome.t_end_s;  // the run's end, as the outcome says
  result.run.phases = m.phases;
  result.loop = loop;

  // The metrics of every capture (each was written as it was taken).
  std::map<std::string, std::vector<double>> err_N, err_ref_N, force_at, area_at, sharp_at;
  std::vector<double> all_err_N, all_ref_N, all_force, all_area, all_sharp;
  for (const FingerprintCaptureRecord& c : m.captures) {
    if (!quality_of.count(c.index)) write_capture(c);
    const sensing::FingerprintQuality q = quality_of[c.index];
    const double force = std::isnan(c.true_N) ? c.measured_N : c.true_N;
    err_N[c.sensor].push_back(force - c.reference_N);
    err_ref_N[c.sensor].push_back(c.reference_N);
    force_at[c.sensor].push_back(force);
    area_at[c.sensor].push_back(q.contact_area_mm2);
    sharp_at[c.sensor].push_back(q.sharpness);
    all_err_N.push_back(force - c.reference_N);
    all_ref_N.push_back(c.reference_N);
    all_force.push_back(force);
    all_area.push_back(q.contact_area_mm2);
    all_sharp.push_back(q.sharpness);
  }

  // Cycle times: approach start to release end, per press that finished.
  std::vector<double> cycle_s;
  std::map<std::string, std::vector<double>> cycle_at;
  for (const PressRecord& p : m.presses) {
    if (std::isnan(p.t_released_s)) continue;
    cycle_s.push_back(p.t_released_s - p.t_approach_s);
    cycle_at[p.sensor].push_back(p.t_released_s - p.t_approach_s);
  }
  const double program_s = result.outcome.t_end_s - m.t_program_start_s;
  const auto cycle_json = [](const std::vector<double>& v) {
    const Stats st = stats_of(v);
    double mx = 0.0;
    for (double x : v) mx = std::max(mx, x);
    return nlohmann::json{{"presses", st.n}, {"mean_s", st.mean}, {"max_s", mx}};
  };
  const auto quality_json = [](const std::vector<double>& force, const std::vector<double>& area,
                               const std::vector<double>& sharp) {
    return nlohmann::json{{"contact_area_mm2", stats_of(area).mean},
                          {"sharpness", stats_of(sharp).mean},
                          {"area_vs_force_correlation", correlation(force, area)},
                          {"sharpness_vs_force_correlation", correlation(force, sharp)}};
  };
  nlohmann::json sensors = nlohmann::json::object();
  for (const BenchSensor& b : run.plan.program->bench) {
    nlohmann::json j;
    j["cycle_time"] = cycle_json(cycle_at[b.name]);
    j["captures"] = force_at[b.name].size();
    if (!force_at[b.name].empty()) {
      j["force_error_at_capture"] = stats_json(err_N[b.name], err_ref_N[b.name]);
      j["quality"] = quality_json(force_at[b.name], area_at[b.name], sharp_at[b.name]);
    }
    sensors[b.name] = j;
  }
  nlohmann::json j{
      {"loop_sensor", f.sensor},
      {"controller", s.force_controller.type},
      {"force_reference_N", f.force_N},
      {"force_truth",
       run.truth.simulated ? "sim contact force" : "measured (no truth on hardware)"},
      {"presses_planned", run.plan.program->presses},
      {"captures_planned", run.plan.program->captures_expected},
      {"presses_completed", static_cast<long>(cycle_s.size())},
      {"captures", m.captures.size()},
      {"program_time_s", program_s},
      {"presses_per_minute",
       program_s > 0.0 ? 60.0 * static_cast<double>(cycle_s.size()) / program_s : 0.0},
      {"cycle_time", cycle_json(cycle_s)},
      {"force_max_measured_N", m.force_max_measured_N},
      {"sensors", sensors},
  };
  if (!all_err_N.empty()) {
    j["force_error_at_capture"] = stats_json(all_err_N, all_ref_N);
    j["quality"] = quality_json(all_force, all_area, all_sharp);
  }
  if (!m.offsets.sliding_N.empty()) {
    j["force_error_sliding"] = stats_json(m.offsets.sliding_N, m.offsets.sliding_reference_N);
  }
  if (!m.offsets.rotating_N.empty()) {
    j["force_error_rotating"] = stats_json(m.offsets.rotating_N, m.offsets.rotating_reference_N);
  }
  if (m.calibration) {
    const WristCalibration& c = *m.calibration;
    nlohmann::json cal{{"samples", c.samples},
                       {"gravity_compensation_in_loop", m.gravity_compensated}};
    if (!c.error.empty()) {
      cal["error"] = c.error;
    } else {
      const Eigen::Vector3d r = c.compensation.centre_of_mass_m();
      const sensing::Wrench& b = c.compensation.bias();
      cal["mass_kg"] = c.compensation.mass_kg();
      cal["centre_of_mass_m"] = {r.x(), r.y(), r.z()};
      cal["bias_force_N"] = {-b.force_n.x(), -b.force_n.y(), -b.force_n.z()};
      cal["bias_torque_Nm"] = {-b.torque_nm.x(), -b.torque_nm.y(), -b.torque_nm.z()};
      cal["force_residual_rms_N"] = c.report.force_residual_rms_n;
      cal["torque_residual_rms_Nm"] = c.report.torque_residual_rms_nm;
    }
    if (run.truth.wrist_load) {
      // The truth: what hangs on the wrist site in the model (the probe's holder and tip),
      // its centre of mass in the site's frame, and the sensor chain's bias.
      const WristLoadTruth load = run.truth.wrist_load();
      const Eigen::Vector3d& com_site = load.p_sensor_com_m;
      cal["true_mass_kg"] = load.mass_kg;
      cal["true_centre_of_mass_m"] = {com_site.x(), com_site.y(), com_site.z()};
      cal["true_bias_force_N"] = s.world.sensors.wrist.bias_N;
    }
    j["wrist_calibration"] = cal;
  }
  j["gravity_compensation"] = m.gravity_compensated;
  result.sections["fingerprint"] = j;
  // A pressing task draws nothing: the drawing's force figures stay at zero.
  result.sections["force"] = force_json(RunMetrics{});
  return result;
}

}  // namespace

const TaskRow kFingerprintProgramTask{
    "fingerprint_program", false,        bench_sensors,    check_fingerprint_task,
    plan_program,          no_rig_check, describe_program, nullptr,
    run_program,           no_outputs};

}  // namespace testbed::tasks
