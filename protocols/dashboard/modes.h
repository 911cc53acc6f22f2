#pragma once
// The state names the UR Dashboard Server prints ("Robotmode: RUNNING", "Safetystatus: NORMAL",
// "PLAYING prog.urp"). Numbers are those of the RTDE outputs robot_mode and safety_status
// (UR "Real-Time Data Exchange" guide), so one value serves the dashboard, RTDE and primary.
#include <optional>
#include <string_view>

namespace testbed::protocols::dashboard {

enum class RobotMode : int {
  NO_CONTROLLER = -1,
  DISCONNECTED = 0,
  CONFIRM_SAFETY = 1,
  BOOTING = 2,
  POWER_OFF = 3,
  POWER_ON = 4,
  IDLE = 5,
  BACKDRIVE = 6,
  RUNNING = 7,
};

// RTDE safety_status (e-Series 5.4+); values 1-9 are also the older safety_mode's.
enum class SafetyStatus : int {
  NORMAL = 1,
  REDUCED = 2,
  PROTECTIVE_STOP = 3,
  RECOVERY = 4,
  SAFEGUARD_STOP = 5,
  SYSTEM_EMERGENCY_STOP = 6,
  ROBOT_EMERGENCY_STOP = 7,
  VIOLATION = 8,
  FAULT = 9,
  AUTOMATIC_MODE_SAFEGUARD_STOP = 10,
  SYSTEM_THREE_POSITION_ENABLING_STOP = 11,
};

// The first word of the `programState` reply.
enum class ProgramState { STOPPED, PLAYING, PAUSED };

std::string_view to_string(RobotMode mode);
std::string_view to_string(SafetyStatus status);
std::string_view to_string(ProgramState state);

// Exact names only (as the server prints them); nullopt for anything else.
std::optional<RobotMode> robot_mode_from_string(std::string_view name);
std::optional<SafetyStatus> safety_status_from_string(std::string_view name);
std::optional<ProgramState> program_state_from_string(std::string_view name);

}  // namespace testbed::protocols::dashboard
