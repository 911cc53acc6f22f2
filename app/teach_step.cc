#include "app/teach_step.h"

#include <fmt/format.h>
#include <poll.h>
#include <unistd.h>

#include <iostream>
#include <string>

#include "app/run_command.h"
#include "tasks/teach.h"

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

std::optional<int> teach_and_replan(PreparedRun& run) {
  const scenario::Scenario& s = run.scenario();
  if (s.task.type != "parallel_lines" || !s.task.lines.teach_in_freedrive) return std::nullopt;
  const tasks::TeachResult taught =
      tasks::teach_two_points(run.rig(), enter_pressed_on_stdin, std::cout);
  if (!taught.result) {
    run.rig().stop();
    fmt::print(stderr, "error: {}\n", taught.result.message);
    return taught.result.kind == hal::ErrorKind::refused ? kExitBadInput : kExitHardwareFault;
  }
  scenario::Scenario with_points = s;
  const auto& a = taught.taught.start_q_rad;
  const auto& b = taught.taught.end_q_rad;
  with_points.task.lines.start_q_rad.assign(a.data(), a.data() + a.size());
  with_points.task.lines.end_q_rad.assign(b.data(), b.data() + b.size());
  try {
    run.plan = tasks::plan_parallel_lines(with_points, run.cell.robot, run.tool, run.home_q_rad);
  } catch (const std::invalid_argument& e) {
    run.rig().stop();
    fmt::print(stderr, "error: the taught points: {}\n", e.what());
    return kExitBadInput;
  }
  tasks::prepend_lift(run.plan, run.cell.robot, run.tool, b, s.task.lines.lift_m,
                      s.task.lines.travel_speed_m_s);
  return std::nullopt;
}

}  // namespace testbed::app
