// libFuzzer target: dashboard text (protocols/dashboard, virtual/ur/dashboard_logic). The
// input is split into lines; each goes to every reply parser (a client reading it) and to the
// virtual dashboard server (a client sending it), 0.25 s apart. Lines "!pstop", "!estop",
// "!release", "!poweroff" inject the controller's faults, "!local" / "!remote" flip the
// pendant's control mode. A reply must be one line, and the
// server's robotmode / programState replies must parse back to its state; otherwise it traps.
// Programs load from fuzz/corpus/dashboard/ (the fuzzers run in the repository root), where
// the seed prog.urp is.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "protocols/dashboard/replies.h"
#include "virtual/ur/dashboard_logic.h"

namespace {

using namespace testbed::protocols::dashboard;
using testbed::virtual_peer::ur::DashboardLogic;
using testbed::virtual_peer::ur::UrControllerStatus;

void parse_as_reply(std::string_view line) {
  parse_robotmode_reply(line);
  parse_safetystatus_reply(line);
  parse_safetymode_reply(line);
  parse_remote_control_reply(line);
  parse_running_reply(line);
  parse_program_state_reply(line);
  parse_polyscope_version_reply(line);
  for (const auto command : {ActionCommand::power_on, ActionCommand::brake_release,
                             ActionCommand::unlock_protective_stop, ActionCommand::stop,
                             ActionCommand::play, ActionCommand::load}) {
    is_success_reply(command, line);
  }
}

bool inject_fault(DashboardLogic& logic, UrControllerStatus& status, std::string_view line,
                  double now_s) {
  if (line == "!local" || line == "!remote")
    status.remote_control = line == "!remote";
  else if (line == "!pstop")
    logic.protective_stop(now_s);
  else if (line == "!estop")
    logic.emergency_stop();
  else if (line == "!release")
    logic.release_emergency_stop();
  else if (line == "!poweroff")
    logic.power_off();
  else
    return false;
  return true;
}

void check_consistent(DashboardLogic& logic, const UrControllerStatus& status, double now_s) {
  const auto mode = parse_robotmode_reply(logic.handle("robotmode", now_s));
  const auto program = parse_program_state_reply(logic.handle("programState", now_s));
  if (mode != status.robot_mode || !program || program->state != status.program_state) {
    __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  UrControllerStatus status;
  status.e_series = size % 2 == 0;  // both command sets
  DashboardLogic logic(status, "fuzz/corpus/dashboard");
  double now_s = 0.0;
  std::size_t start = 0;
  while (start <= text.size() && !logic.quit_requested()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    now_s += 0.25;
    parse_as_reply(line);
    if (inject_fault(logic, status, line, now_s)) continue;
    const std::string reply = logic.handle(line, now_s);
    if (reply.find('\n') != std::string::npos) __builtin_trap();
    parse_as_reply(reply);
    check_consistent(logic, status, now_s);
  }
  return 0;
}
