#include "app/run_command.h"

#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <optional>

#include "app/drawing_outputs.h"
#include "app/fingerprint_run.h"
#include "app/force_run.h"
#include "app/metrics_json.h"
#include "app/prepared_run.h"
#include "app/progress_bar.h"
#include "app/render_observer.h"
#include "app/stop_on_signal.h"
#include "app/teach_step.h"
#include "outputs/paper_image.h"
#include "outputs/reserved_file.h"
#include "report/comparison.h"
#include "report/run_report.h"
#include "scenario/yaml_writer.h"
#include "tasks/ink_metrics.h"
#include "tasks/task_runner.h"
#include "tasks/tracker_factory.h"

namespace testbed::app {

namespace fs = std::filesystem;

namespace {

// The pen's line width (the model's pen tip), for the renders, paper.png and strokes.svg.
constexpr double kPenWidth_m = 0.0008;

std::vector<std::string> with_seed(std::vector<std::string> overrides,
                                   std::optional<int64_t> seed) {
  if (seed) overrides.push_back(fmt::format("seed={}", *seed));
  return overrides;
}

void write_text(const fs::path& file, const std::string& text) {
  if (std::string error = outputs::write_file_atomically(file, text); !error.empty()) {
    throw std::runtime_error(error);
  }
}

// metrics.json holds this from the start of the motion until the run's end replaces it, so a
// run whose process is killed, or whose disk fills, still leaves a readable file. The room
// reserved is what the final file may take in place when there is no room for its copy.
constexpr std::size_t kMetricsReservedBytes = 64 * 1024;

std::string running_metrics(const scenario::Scenario& s) {
  return nlohmann::json{{"scenario", s.name},
                        {"outcome",
                         {{"status", "running"},
                          {"message", "the run has not ended (or its process was killed)"}}}}
             .dump(2) +
         "\n";
}

// What metrics.json says when the whole file does not fit in its reserved room on a full disk.
std::string short_metrics(const nlohmann::json& metrics) {
  nlohmann::json out;
  for (const char* key : {"scenario", "cell", "backend", "outcome", "output_errors"}) {
    if (metrics.contains(key)) out[key] = metrics[key];
  }
  out["truncated"] = "the full metrics did not fit on the disk";
  return out.dump(2) + "\n";
}

int exit_code(tasks::RunStatus s) {
  switch (s) {
    case tasks::RunStatus::completed:
      return kExitOk;
    case tasks::RunStatus::safety_stop:
      return kExitSafetyStop;
    case tasks::RunStatus::hardware_fault:
      return kExitHardwareFault;
    case tasks::RunStatus::interrupted:
      return kExitInterrupted;
    case tasks::RunStatus::io_error:
      return kExitIoError;
  }
  return kExitHardwareFault;
}

// Removes what an earlier run left in the folder, so nothing stale sits beside new outputs.
void clear_run_outputs(const fs::path& dir, const std::vector<std::string>& cameras) {
  for (const char* f : {"scenario.resolved.yaml", "log.csv", "ink.csv", "metrics.json", "paper.png",
                        "strokes.svg", "image.png"}) {
    fs::remove(dir / f);
  }
  for (const auto& c : cameras) fs::remove(dir / (c + ".mp4"));
  fs::remove_all(dir / "frames");
  fs::remove(dir / "metrics.json.tmp");
  fs::remove(dir / "captures.csv");
  fs::remove_all(dir / "captures");
}

// metrics.json of a task that presses rather than draws: the run's sections without ink and
// tracking.
nlohmann::json pressing_task_metrics(const scenario::Scenario& s, const tasks::RunOutcome& outcome,
                                     long cycles, const std::vector<tasks::PhaseRecord>& phases,
                                     std::chrono::steady_clock::time_point wall_start) {
  tasks::RunMetrics run_metrics;
  run_metrics.cycles = cycles;
  run_metrics.t_end_s = outcome.t_end_s;
  run_metrics.phases = phases;
  nlohmann::json metrics = make_metrics_json(
      s, outcome, run_metrics, {},
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
  metrics.erase("ink");
  metrics.erase("tracking");
  return metrics;
}

}  // namespace

int validate_command(const fs::path& scenario_file, const std::vector<std::string>& overrides) {
  try {
    const PreparedRun run = prepare_run(scenario_file, overrides, /*render=*/true);
    const scenario::Scenario& s = run.scenario();
    if (s.task.type == "force_control") {
      fmt::print(
          "{}: ok ({} cell, force_control on the {}: {} controller, {} reference, {} s "
          "at {} Hz, force limit {} N)\n",
          scenario_file.string(), s.cell,
          s.task.force.plant == "cell" ? s.task.force.sensor + " sensor" : "linear model",
          s.force_controller.type, s.task.force.reference.type, s.task.force.control_s,
          s.control.rate_hz, s.safety.max_tool_force_N);
      return kExitOk;
    }
    if (run.program) {
      fmt::print(
          "{}: ok ({} cell, fingerprint_program: {} phases, {} presses, {} captures, "
          "{} N, force limit {} N)\n",
          scenario_file.string(), s.cell, run.program->phases.size(), run.program->presses,
          run.program->captures_expected, s.task.fingerprint.force_N, s.safety.max_tool_force_N);
      return kExitOk;
    }
    fmt::print("{}: ok ({} cell, {} task, {} phases, about {:.1f} s of motion)\n",
               scenario_file.string(), s.cell, s.task.type, run.plan.phases.size(),
               run.plan.expected_duration_s);
    return kExitOk;
  } catch (const scenario::ScenarioError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
}

int run_command(const RunRequest& request) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::optional<PreparedRun> prepared;
  try {
    prepared.emplace(prepare_run(request.scenario_file, with_seed(request.overrides, request.seed),
                                 !request.no_render));
  } catch (const scenario::ScenarioError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  PreparedRun& run = *prepared;
  const scenario::Scenario& s = run.scenario();
  const fs::path out_dir = !request.out_dir.empty() ? fs::path(request.out_dir)
                           : !s.outputs.dir.empty() ? fs::path(s.outputs.dir)
                                                    : fs::path("renders") / s.name;
  const bool render = s.outputs.render.enabled && !request.no_render && run.sim;

  try {
    fs::create_directories(out_dir);
    clear_run_outputs(out_dir, s.outputs.render.cameras);
    write_text(out_dir / "scenario.resolved.yaml", scenario::to_yaml(s));
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: output folder {}: {}\n", out_dir.string(), e.what());
    return kExitBadInput;
  }

  const bool drawing = s.cell == "ur5_draw";
  tool::InkRecorder ink(s.paper, drawing ? out_dir / "ink.csv" : fs::path());
  std::unique_ptr<RenderObserver> renderer;
  if (render) {
    try {
      renderer = std::make_unique<RenderObserver>(run.sim->world(), s.outputs.render, out_dir,
                                                  drawing ? &ink : nullptr, kPenWidth_m);
    } catch (const std::exception& e) {
      fmt::print(stderr, "error: renderer: {}\n", e.what());
      return kExitHardwareFault;
    }
    RenderObserver* r = renderer.get();
    run.sim->add_observer([r](const sim::World& w) { r->on_tick(w); });
  }

  ProgressBar progress;
  tasks::RunOptions options;
  options.duration_cap_s = s.duration_s;
  options.log_every_n_cycles = s.outputs.log_every_n_cycles;
  options.log_csv = out_dir / "log.csv";
  // From here to the task's end Ctrl-C and SIGTERM stop the robot safely and keep the log (the
  // control loops look at the flag each cycle; a teach step's freedrive does not, it ends by its
  // own timeout); the handlers go whichever way this function returns.
  std::optional<StopOnSignal> signals(std::in_place);
  options.stop_requested = &signals->stop();
  options.progress = [&progress](double t, double end) { progress.update(t, end); };

  for (const BeliefDifference& d : run.belief_differences) {
    fmt::print("note: {} = {} (what the robot side is told) differs from the simulated tool's {}\n",
               d.key, d.belief, d.world);
  }
  options.watchdog_s = s.control.watchdog_limit_s();

  if (const auto failed = teach_and_replan(run)) return *failed;
  std::optional<outputs::ReservedFile> metrics_file;
  try {
    metrics_file.emplace(out_dir / "metrics.json", running_metrics(s), kMetricsReservedBytes);
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitIoError;
  }
  // A failed write of the ink log stops the motion as the loop's own log does.
  options.output_failure = [&ink] { return ink.failure(); };

  nlohmann::json metrics;
  tasks::RunOutcome outcome;
  long cycles = 0;
  if (s.task.type == "force_control") {
    ForceRunResult force;
    try {
      force = run_force_task(run, options);
    } catch (const std::exception& e) {
      run.rig().stop();
      force.outcome = {tasks::RunStatus::hardware_fault, e.what(), run.rig().clock().time_s(), {}};
    }
    progress.finish();
    outcome = force.outcome;
    cycles = force.cycles;
    metrics = pressing_task_metrics(s, outcome, force.cycles, force.phases, wall_start);
    metrics["force"] = {{"tool_force_max_N", force.force_control["force_max_measured_N"]}};
    metrics["force_control"] = force.force_control;
    if (s.task.force.plant == "cell") add_loop_json(metrics, force.loop);
  } else if (s.task.type == "fingerprint_program") {
    FingerprintRunResult fp = run_fingerprint_task(run, options, out_dir);
    progress.finish();
    outcome = fp.outcome;
    cycles = fp.cycles;
    metrics = pressing_task_metrics(s, outcome, fp.cycles, fp.phases, wall_start);
    metrics["fingerprint"] = fp.fingerprint;
    add_loop_json(metrics, fp.loop);
  } else {
    const tasks::SafetyMonitor safety(s.safety, run.cell.robot,
                                      drawing ? s.paper.center_m[2] : -1e9, s.tool.travel_m);
    // A drawing must touch the paper: at every pen-down, near where the paper should be.
    std::optional<tasks::ContactCheck> contact;
    if (drawing && s.task.type != "hold") {
      contact = tasks::ContactCheck{s.paper.center_m[2], ink.contact_threshold_N(),
                                    s.safety.contact_height_tolerance_m};
    }
    tasks::TaskRunner runner(run.rig(), run.cell.robot, run.tool,
                             tasks::make_pose_tracker(s, run.cell.robot, run.tool), safety, &ink,
                             contact);
    try {
      outcome = runner.run(run.plan, options);
    } catch (const std::exception& e) {
      // Anything unexpected (a renderer failure, a full disk) still ends with a safe stop.
      run.rig().stop();
      outcome = {tasks::RunStatus::hardware_fault, e.what(), run.rig().clock().time_s(), {}};
    }
    progress.finish();
    cycles = runner.metrics().cycles;
    const tasks::InkMetrics ink_metrics = tasks::measure_ink(ink);
    metrics = make_metrics_json(
        s, outcome, runner.metrics(), ink_metrics,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
    add_loop_json(metrics, runner.loop_stats());
    metrics["tracking"]["pen_downs_checked"] = runner.metrics().pen_downs_checked;
    metrics["tracking"]["contact_height_error_max_mm"] =
        runner.metrics().contact_height_error_max_m * 1e3;
    if (run.plan.lines) {
      try {
        metrics["lines"] = make_lines_json(
            tasks::measure_two_lines(ink.strokes_on_paper(), run.plan.lines->taught_start,
                                     run.plan.lines->taught_end),
            *run.plan.lines);
      } catch (const std::invalid_argument& e) {
        metrics["lines"] = {{"error", e.what()}};  // e.g. a run stopped before line 2
      }
    }
    if (run.plan.image) {
      metrics["drawing"] =
          make_drawing_json(*run.plan.image, ink.strokes_on_paper(), runner.metrics().phases);
    }
  }
  if (!run.belief_differences.empty()) {
    nlohmann::json d = nlohmann::json::array();
    for (const BeliefDifference& b : run.belief_differences) {
      d.push_back({{"key", b.key}, {"belief", b.belief}, {"world", b.world}});
    }
    metrics["tool_belief_vs_world"] = d;
  }
  signals.reset();  // the task is over: a Ctrl-C while the outputs are written ends the process
  std::string render_error;
  if (renderer) {
    try {
      renderer->close();  // the frame writer's queue written out, the videos finalised
    } catch (const std::exception& e) {
      render_error = e.what();  // the run's log and metrics are still written below
      fmt::print(stderr, "error: renderer: {}\n", render_error);
    }
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (renderer) {
    metrics["render"] = {{"cameras", renderer->cameras()},
                         {"video_frames_per_camera", renderer->frames()},
                         {"png_stills_per_camera", renderer->png_frames()},
                         {"fps", s.outputs.render.fps},
                         // 0 waits: encoding kept up with the loop's renders
                         {"frame_writer_waits", renderer->writer_waits()},
                         {"frame_writer_max_queue", renderer->writer_max_depth()}};
    if (!render_error.empty()) metrics["render"]["error"] = render_error;
  }
  if (run.sim) {
    // What the physics ran at (the scenario's physics.timestep_s or the model's own).
    metrics["physics"] = {{"timestep_s", run.sim->world().timestep_s()},
                          {"steps_per_cycle", run.sim->substeps_per_tick()}};
  }
  // The run's other files, then metrics.json saying what could not be written. A failed write
  // after the motion (a full disk) is the run's I/O error unless it had already ended otherwise.
  std::vector<std::string> output_errors;
  const auto keep_going = [&output_errors](const std::function<void()>& write) {
    try {
      write();
    } catch (const std::exception& e) {
      output_errors.emplace_back(e.what());
    }
  };
  if (std::string failure = ink.failure(); !failure.empty()) output_errors.push_back(failure);
  // A failed render did not stop the motion (its log is the run's record), but its videos or
  // stills are missing: the run's end says so.
  if (!render_error.empty()) output_errors.push_back(render_error);
  if (drawing) {
    keep_going([&] {
      outputs::write_png(out_dir / "paper.png",
                         outputs::draw_paper(ink.paper_geometry(), ink.strokes_on_paper(),
                                             {4.0, kPenWidth_m * 1e3, 50.0, s.name}));
    });
  }
  if (run.plan.image) {
    keep_going(
        [&] { write_drawing_files(out_dir, *run.plan.image, ink.paper_geometry(), kPenWidth_m); });
  }
  if (renderer && !renderer->error().empty()) {
    metrics["render"]["frames_skipped"] = renderer->frames_skipped();
  }
  if (!output_errors.empty()) {
    metrics["output_errors"] = output_errors;
    if (outcome.status == tasks::RunStatus::completed) {
      outcome.status = tasks::RunStatus::io_error;
      outcome.message = "output: " + output_errors.front();
      metrics["outcome"]["status"] = tasks::to_string(outcome.status);
      metrics["outcome"]["message"] = outcome.message;
    }
  }
  const std::string metrics_text = metrics.dump(2) + "\n";
  if (std::string error = metrics_file->replace(metrics_text, short_metrics(metrics));
      !error.empty()) {
    fmt::print(stderr, "error: {}\n", error);
    if (outcome.status == tasks::RunStatus::completed) {
      outcome.status = tasks::RunStatus::io_error;
      outcome.message = "output: " + error;
    }
  }

  try {
    report::write_run_report(out_dir);
  } catch (const std::exception& e) {
    // The run's data is on disk; a failed page is worth a warning, not a failed run.
    fmt::print(stderr, "warning: report.html not written: {}\n", e.what());
  }

  fmt::print("{}: {} after {:.2f} s sim time ({} cycles, {:.1f} s wall)\n", s.name,
             tasks::to_string(outcome.status), outcome.t_end_s, cycles, wall_s);
  if (outcome.status != tasks::RunStatus::completed) fmt::print(stderr, "{}\n", outcome.message);
  fmt::print("outputs in {}/: report.html scenario.resolved.yaml log.csv metrics.json plots/",
             out_dir.string());
  if (drawing) fmt::print(" ink.csv paper.png");
  if (run.program) fmt::print(" captures.csv captures/");
  if (run.plan.image) fmt::print(" strokes.svg image.png");
  if (renderer) {
    for (const auto& c : renderer->cameras()) fmt::print(" {}.mp4", c);
    fmt::print(" ({} video frames per camera", renderer->frames());
    if (s.outputs.render.png_frames)
      fmt::print(", {} PNG stills each in frames/", renderer->png_frames());
    fmt::print(")");
  }
  fmt::print("\n");
  return exit_code(outcome.status);
}

int report_command(const std::filesystem::path& run_dir) {
  try {
    fmt::print("{}\n", report::write_run_report(run_dir).string());
    return kExitOk;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
}

int compare_command(const std::vector<std::filesystem::path>& run_dirs,
                    const std::filesystem::path& out_dir) {
  report::ComparisonOptions options;
  options.key_metrics.insert(
      options.key_metrics.end(),
      {"tracking.path_position_error_max_mm", "tracking.path_rotation_error_max_deg",
       "tracking.final_position_error_cm", "run.sim_time_s"});
  options.bar_metrics = {"tracking.draw_tip_error_rms_mm",
                         "tracking.path_position_error_max_mm",
                         "tracking.path_rotation_error_max_deg",
                         "lines.spacing_mm",
                         "lines.angle_deg",
                         "lines.line1_straightness_mm",
                         "lines.line2_straightness_mm",
                         "square.perimeter_error_mm"};
  try {
    for (const auto& f : report::write_comparison(run_dirs, out_dir, options)) {
      fmt::print("{}\n", f.string());
    }
    return kExitOk;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace testbed::app
