#pragma once
// Reply lines of the UR Dashboard Server (TCP 29999, one line per command, '\n' terminated; the
// lines here are without it). Sources: UR support articles "Dashboard Server e-Series, port
// 29999" and "Dashboard Server CB-Series, port 29999" (reply strings), cross-checked against
// the reply patterns UR's own client library (URCL) waits for.
//
// Formatters are what the virtual controller sends; parsers are what a client reads. Parsers
// never throw and return nullopt for any line that is not exactly the documented form (a
// trailing '\r' or spaces are dropped first: some clients read "\r\n").
#include <optional>
#include <string>
#include <string_view>

#include "protocols/dashboard/modes.h"

namespace testbed::protocols::dashboard {

// Sent once by the server when a client connects, before any command.
inline constexpr std::string_view kWelcomeLine = "Connected: Universal Robots Dashboard Server";

// "Robotmode: RUNNING"
std::string robotmode_reply(RobotMode mode);
// "Safetystatus: NORMAL" (e-Series 5.4+)
std::string safetystatus_reply(SafetyStatus status);
// "Safetymode: NORMAL"
std::string safetymode_reply(SafetyStatus status);
// "Program running: true"
std::string running_reply(bool running);
// "PLAYING prog.urp"; "<unnamed>" stands for no loaded program.
std::string program_state_reply(ProgramState state, std::string_view program_name);

std::optional<RobotMode> parse_robotmode_reply(std::string_view line);
std::optional<SafetyStatus> parse_safetystatus_reply(std::string_view line);
std::optional<SafetyStatus> parse_safetymode_reply(std::string_view line);
// `is in remote control`: "true" / "false".
std::optional<bool> parse_remote_control_reply(std::string_view line);
// `running`: "Program running: true" / "Program running: false"; also the older
// "Robot running: True" / "Robot running: False" the CB-Series article lists.
std::optional<bool> parse_running_reply(std::string_view line);

struct ProgramStateReply {
  ProgramState state = ProgramState::STOPPED;
  std::string program_name;  // "<unnamed>" when none is loaded, as the server prints it
};
// `programState`: "<STATE> <program name>".
std::optional<ProgramStateReply> parse_program_state_reply(std::string_view line);

struct PolyscopeVersion {
  int major = 0;
  int minor = 0;
  int bugfix = 0;
  int build = 0;
};
// `PolyscopeVersion`: "URSoftware 5.11.1.108318 (Nov 19 2021)". The build number and the date
// in brackets may be absent on older software; any other shape is nullopt.
std::optional<PolyscopeVersion> parse_polyscope_version_reply(std::string_view line);

// The commands whose reply is a fixed success line (or "Loading program: ..." for load).
enum class ActionCommand { power_on, brake_release, unlock_protective_stop, stop, play, load };
bool is_success_reply(ActionCommand command, std::string_view line);

}  // namespace testbed::protocols::dashboard
