#include "runner/run_scenario.h"

#include <fmt/format.h>

#include <chrono>
#include <memory>

#include "outputs/paper_image.h"
#include "outputs/reserved_file.h"
#include "report/run_report.h"
#include "runner/prepared_run.h"
#include "runner/render_observer.h"
#include "runner/run_metrics.h"
#include "scenario/yaml_writer.h"
#include "sim/model_queries.h"
#include "tool/ink_recorder.h"

namespace testbed::runner {

namespace fs = std::filesystem;

namespace {

using Level = RunObserver::Level;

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

// The simulator's truth for the task's logs and metrics (nothing on hardware).
tasks::TaskTruth truth_of(const std::shared_ptr<hal::sim::SimBackend>& sim, const Cell& cell) {
  tasks::TaskTruth truth;
  if (!sim) return truth;
  const hal::sim::SimBackend* backend = sim.get();
  truth.simulated = true;
  truth.plate_force_N = [backend] { return backend->true_plate_force_N(); };
  truth.wrist_force_N = [backend] { return backend->true_wrist_force_z_N(); };
  if (const hal::sim::SimFingerprintSensor* fp = backend->sim_fingerprint()) {
    truth.fingerprint_contact_N = [fp](const std::string& sensor) {
      return fp->true_contact(sensor).force_N;
    };
  }
  // The IRB120 cell's: the probe's rubber on the plate's load cell, and the probe's holder and
  // tip on the wrist sensor (asked only by its tasks).
  if (cell.surface_joint.empty()) return truth;
  truth.contact = [backend, tool = cell.tool_joint, surface = cell.surface_joint] {
    const sim::ContactTruth c = sim::series_contact(backend->world(), tool, surface);
    return tasks::ContactTruth{c.stiffness_N_m, c.damping_N_s_m};
  };
  truth.wrist_load = [backend, body = cell.wrist_load_body, site = cell.wrist_sensor_site] {
    const sim::LoadOnSensor load = sim::load_on_sensor(backend->world(), body, site);
    return tasks::WristLoadTruth{load.mass_kg, load.p_site_com_m};
  };
  return truth;
}

class Messages {
 public:
  explicit Messages(const RunObserver& o) : o_(o) {}
  void operator()(Level level, const std::string& text) const {
    if (o_.message) o_.message(level, text);
  }

 private:
  const RunObserver& o_;
};

}  // namespace

CheckResult check_scenario(const fs::path& scenario_file,
                           const std::vector<std::string>& overrides) {
  try {
    const PreparedRun run = prepare_run(scenario_file, overrides, /*render=*/true);
    return {kExitOk, {}, run.task->describe(run.scenario(), run.plan)};
  } catch (const scenario::ScenarioError& e) {
    return {kExitBadInput, e.what(), {}};
  }
}

RunResult run_scenario(const RunRequest& request, const RunObserver& observer) {
  const auto wall_start = std::chrono::steady_clock::now();
  const Messages tell(observer);
  RunResult result;
  const auto failed = [&result](int code, std::string error) {
    result.exit_code = code;
    result.error = std::move(error);
    return result;
  };
  std::optional<PreparedRun> prepared;
  try {
    prepared.emplace(prepare_run(request.scenario_file, with_seed(request.overrides, request.seed),
                                 !request.no_render));
  } catch (const scenario::ScenarioError& e) {
    return failed(kExitBadInput, e.what());
  }
  PreparedRun& run = *prepared;
  const scenario::Scenario& s = run.scenario();
  result.scenario_name = s.name;
  const fs::path out_dir = !request.out_dir.empty() ? fs::path(request.out_dir)
                           : !s.outputs.dir.empty() ? fs::path(s.outputs.dir)
                                                    : fs::path("renders") / s.name;
  result.out_dir = out_dir;
  const bool render = s.outputs.render.enabled && !request.no_render && run.sim;

  try {
    fs::create_directories(out_dir);
    clear_run_outputs(out_dir, s.outputs.render.cameras);
    write_text(out_dir / "scenario.resolved.yaml", scenario::to_yaml(s));
  } catch (const std::exception& e) {
    return failed(kExitBadInput, fmt::format("output folder {}: {}", out_dir.string(), e.what()));
  }

  const bool drawing = s.cell == "ur5_draw";
  tool::InkRecorder ink(s.paper, drawing ? out_dir / "ink.csv" : fs::path());
  std::unique_ptr<RenderObserver> renderer;
  if (render) {
    try {
      renderer = std::make_unique<RenderObserver>(run.sim->world(), s.outputs.render, out_dir,
                                                  drawing ? &ink : nullptr, tool::kPenWidth_m);
    } catch (const std::exception& e) {
      return failed(kExitHardwareFault, fmt::format("renderer: {}", e.what()));
    }
    RenderObserver* r = renderer.get();
    run.sim->add_observer([r](const sim::World& w) { r->on_tick(w); });
  }

  tasks::RunOptions options;
  options.duration_cap_s = s.duration_s;
  options.log_every_n_cycles = s.outputs.log_every_n_cycles;
  options.log_csv = out_dir / "log.csv";
  // From here to the task's end the caller's stop request (Ctrl-C, SIGTERM) stops the robot
  // safely and keeps the log (the control loops look at the flag each cycle; a teach step's
  // freedrive does not, it ends by its own timeout); task_ended whichever way this returns.
  struct TaskEnded {
    const RunObserver& o;
    bool pending = true;
    void operator()() {
      if (pending && o.task_ended) o.task_ended();
      pending = false;
    }
    ~TaskEnded() { (*this)(); }
  } task_ended{observer};
  options.stop_requested = observer.task_starting ? observer.task_starting() : nullptr;
  options.progress = observer.progress;

  for (const BeliefDifference& d : run.belief_differences) {
    tell(Level::note,
         fmt::format("note: {} = {} (what the robot side is told) differs from the simulated "
                     "tool's {}",
                     d.key, d.belief, d.world));
  }
  options.watchdog_s = s.control.watchdog_limit_s();

  const tasks::TaskSetup setup = run.setup();
  if (run.task->before_run) {
    const tasks::OperatorInput input{observer.operator_confirmed, observer.operator_prompts};
    if (const auto failure = run.task->before_run(run.rig(), setup, run.plan, input)) {
      return failed(failure->bad_input ? kExitBadInput : kExitHardwareFault, failure->message);
    }
  }
  std::optional<outputs::ReservedFile> metrics_file;
  try {
    metrics_file.emplace(out_dir / "metrics.json", running_metrics(s), kMetricsReservedBytes);
  } catch (const std::exception& e) {
    return failed(kExitIoError, e.what());
  }
  // A failed write of the ink log stops the motion as the loop's own log does.
  options.output_failure = [&ink] { return ink.failure(); };

  tasks::TaskRun task_run{
      run.rig(), setup, run.plan, options, out_dir, ink, truth_of(run.sim, run.cell)};
  tasks::TaskResult task = run.task->run(task_run);
  task_ended();  // the task is over: a Ctrl-C while the outputs are written ends the process
  tasks::RunOutcome& outcome = task.outcome;
  nlohmann::json metrics = make_metrics_json(
      s, outcome, task.run,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
  metrics.update(task.sections);
  if (task.loop) {
    for (const std::string& note : add_loop_json(metrics, *task.loop)) {
      tell(note.rfind("warning", 0) == 0 ? Level::warning : Level::note, note);
    }
  }
  if (!run.belief_differences.empty()) {
    nlohmann::json d = nlohmann::json::array();
    for (const BeliefDifference& b : run.belief_differences) {
      d.push_back({{"key", b.key}, {"belief", b.belief}, {"world", b.world}});
    }
    metrics["tool_belief_vs_world"] = d;
  }
  std::string render_error;
  if (renderer) {
    try {
      renderer->close();  // the frame writer's queue written out, the videos finalised
    } catch (const std::exception& e) {
      render_error = e.what();  // the run's log and metrics are still written below
      tell(Level::error, fmt::format("error: renderer: {}", render_error));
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
                                             {4.0, tool::kPenWidth_m * 1e3, 50.0, s.name}));
    });
  }
  keep_going([&] { run.task->write_outputs(task_run, tool::kPenWidth_m); });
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
    tell(Level::error, fmt::format("error: {}", error));
    if (outcome.status == tasks::RunStatus::completed) {
      outcome.status = tasks::RunStatus::io_error;
      outcome.message = "output: " + error;
    }
  }

  try {
    report::write_run_report(out_dir);
  } catch (const std::exception& e) {
    // The run's data is on disk; a failed page is worth a warning, not a failed run.
    tell(Level::warning, fmt::format("warning: report.html not written: {}", e.what()));
  }

  result.ran = true;
  result.exit_code = exit_code(outcome.status);
  result.status = tasks::to_string(outcome.status);
  result.message = outcome.message;
  result.sim_time_s = outcome.t_end_s;
  result.cycles = task.run.cycles;
  result.wall_time_s = wall_s;
  result.metrics = std::move(metrics);
  result.files = {"report.html", "scenario.resolved.yaml", "log.csv", "metrics.json", "plots/"};
  if (drawing) result.files.insert(result.files.end(), {"ink.csv", "paper.png"});
  result.files.insert(result.files.end(), run.plan.files.begin(), run.plan.files.end());
  if (renderer) {
    for (const auto& c : renderer->cameras()) result.files.push_back(c + ".mp4");
    result.cameras = renderer->cameras();
    result.render_frames_per_camera = renderer->frames();
    result.png_stills_per_camera = renderer->png_frames();
    result.png_stills = s.outputs.render.png_frames;
  }
  return result;
}

}  // namespace testbed::runner
