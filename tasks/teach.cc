#include "tasks/teach.h"

#include <fmt/format.h>

namespace testbed::tasks {

namespace {

hal::Result wait_for_enter(hal::Rig& rig, const std::function<bool()>& enter_pressed,
                           double timeout_s, Eigen::VectorXd& q_out) {
  const double t0 = rig.clock().time_s();
  for (;;) {
    if (hal::Result r = rig.clock().wait_for_tick(); !r) return r;
    hal::ArmState s;
    if (hal::Result r = rig.arm().read(s); !r) return r;
    if (enter_pressed()) {
      q_out = s.q_rad;
      return hal::Result::ok();
    }
    if (rig.clock().time_s() - t0 > timeout_s) {
      return hal::Result::error(hal::ErrorKind::refused,
                                fmt::format("teach: no Enter within {} s", timeout_s));
    }
  }
}

}  // namespace

TeachResult teach_two_points(hal::Rig& rig, const std::function<bool()>& enter_pressed,
                             std::ostream& prompt, double timeout_s) {
  TeachResult out;
  if (!rig.arm().supports_freedrive()) {
    out.result = hal::Result::error(
        hal::ErrorKind::refused,
        "teach: this arm backend has no freedrive; give the taught points in the scenario "
        "(task.lines.start_q_rad and end_q_rad, or start_on_paper_m and end_on_paper_m)");
    return out;
  }
  if (hal::Result r = rig.start(); !r) return {r, {}};
  if (hal::Result r = rig.arm().set_freedrive(true); !r) return {r, {}};
  prompt << "Freedrive is on: move the pen tip onto the START point of line 1 (pen touching "
            "the paper, upright), then press Enter.\n"
         << std::flush;
  out.result = wait_for_enter(rig, enter_pressed, timeout_s, out.taught.start_q_rad);
  if (out.result) {
    prompt << "Recorded. Now move the pen tip onto the END point of line 2, then press Enter.\n"
           << std::flush;
    out.result = wait_for_enter(rig, enter_pressed, timeout_s, out.taught.end_q_rad);
  }
  if (hal::Result r = rig.arm().set_freedrive(false); !r && out.result) out.result = r;
  if (out.result) prompt << "Recorded. Freedrive is off; the arm lifts and goes home.\n";
  return out;
}

}  // namespace testbed::tasks
