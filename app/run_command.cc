#include "app/run_command.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <poll.h>
#include <unistd.h>

#include <iostream>
#include <optional>

#include "app/progress_bar.h"
#include "app/stop_on_signal.h"
#include "report/comparison.h"
#include "report/run_report.h"

namespace testbed::app {

namespace {

// True when a line (Enter) is waiting on stdin; never blocks, so the control loop keeps ticking.
bool enter_pressed_on_stdin() {
  pollfd fd{STDIN_FILENO, POLLIN, 0};
  if (poll(&fd, 1, 0) <= 0 || !(fd.revents & POLLIN)) return false;
  std::string line;
  std::getline(std::cin, line);
  return true;
}

}  // namespace

int validate_command(const std::filesystem::path& scenario_file,
                     const std::vector<std::string>& overrides) {
  const runner::CheckResult checked = runner::check_scenario(scenario_file, overrides);
  if (checked.exit_code != kExitOk) {
    fmt::print(stderr, "error: {}\n", checked.error);
    return checked.exit_code;
  }
  fmt::print("{}: ok ({})\n", scenario_file.string(), checked.summary);
  return kExitOk;
}

int run_command(const RunRequest& request) {
  ProgressBar progress;
  // While the task moves the robot, Ctrl-C and SIGTERM stop it safely and keep the log; the
  // handlers go when the task ends (a Ctrl-C while the outputs are written ends the process).
  std::optional<StopOnSignal> signals;
  runner::RunObserver observer;
  observer.message = [](runner::RunObserver::Level level, const std::string& text) {
    fmt::print(level == runner::RunObserver::Level::note ? stdout : stderr, "{}\n", text);
  };
  observer.task_starting = [&signals] { return &signals.emplace().stop(); };
  observer.task_ended = [&signals, &progress] {
    progress.finish();
    signals.reset();
  };
  observer.progress = [&progress](double t, double end) { progress.update(t, end); };
  observer.operator_confirmed = enter_pressed_on_stdin;
  observer.operator_prompts = &std::cout;
  const runner::RunResult r = runner::run_scenario(request, observer);
  if (!r.ran) {
    fmt::print(stderr, "error: {}\n", r.error);
    return r.exit_code;
  }
  fmt::print("{}: {} after {:.2f} s sim time ({} cycles, {:.1f} s wall)\n", r.scenario_name,
             r.status, r.sim_time_s, r.cycles, r.wall_time_s);
  if (r.status != "completed") fmt::print(stderr, "{}\n", r.message);
  fmt::print("outputs in {}/: {}", r.out_dir.string(), fmt::join(r.files, " "));
  if (r.render_frames_per_camera >= 0) {
    fmt::print(" ({} video frames per camera", r.render_frames_per_camera);
    if (r.png_stills) fmt::print(", {} PNG stills each in frames/", r.png_stills_per_camera);
    fmt::print(")");
  }
  fmt::print("\n");
  return r.exit_code;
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
