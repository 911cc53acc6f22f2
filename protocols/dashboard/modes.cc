#include "protocols/dashboard/modes.h"

#include <array>
#include <utility>

namespace testbed::protocols::dashboard {
namespace {

template <typename Enum, std::size_t N>
using NameTable = std::array<std::pair<Enum, std::string_view>, N>;

constexpr NameTable<RobotMode, 9> kRobotModeNames{{
    {RobotMode::NO_CONTROLLER, "NO_CONTROLLER"},
    {RobotMode::DISCONNECTED, "DISCONNECTED"},
    {RobotMode::CONFIRM_SAFETY, "CONFIRM_SAFETY"},
    {RobotMode::BOOTING, "BOOTING"},
    {RobotMode::POWER_OFF, "POWER_OFF"},
    {RobotMode::POWER_ON, "POWER_ON"},
    {RobotMode::IDLE, "IDLE"},
    {RobotMode::BACKDRIVE, "BACKDRIVE"},
    {RobotMode::RUNNING, "RUNNING"},
}};

constexpr NameTable<SafetyStatus, 11> kSafetyStatusNames{{
    {SafetyStatus::NORMAL, "NORMAL"},
    {SafetyStatus::REDUCED, "REDUCED"},
    {SafetyStatus::PROTECTIVE_STOP, "PROTECTIVE_STOP"},
    {SafetyStatus::RECOVERY, "RECOVERY"},
    {SafetyStatus::SAFEGUARD_STOP, "SAFEGUARD_STOP"},
    {SafetyStatus::SYSTEM_EMERGENCY_STOP, "SYSTEM_EMERGENCY_STOP"},
    {SafetyStatus::ROBOT_EMERGENCY_STOP, "ROBOT_EMERGENCY_STOP"},
    {SafetyStatus::VIOLATION, "VIOLATION"},
    {SafetyStatus::FAULT, "FAULT"},
    {SafetyStatus::AUTOMATIC_MODE_SAFEGUARD_STOP, "AUTOMATIC_MODE_SAFEGUARD_STOP"},
    {SafetyStatus::SYSTEM_THREE_POSITION_ENABLING_STOP, "SYSTEM_THREE_POSITION_ENABLING_STOP"},
}};

constexpr NameTable<ProgramState, 3> kProgramStateNames{{
    {ProgramState::STOPPED, "STOPPED"},
    {ProgramState::PLAYING, "PLAYING"},
    {ProgramState::PAUSED, "PAUSED"},
}};

template <typename Enum, std::size_t N>
std::string_view name_of(const NameTable<Enum, N>& table, Enum value) {
  for (const auto& [entry, name] : table) {
    if (entry == value) return name;
  }
  return "UNKNOWN";  // only for a value cast from an out-of-range integer
}

template <typename Enum, std::size_t N>
std::optional<Enum> value_of(const NameTable<Enum, N>& table, std::string_view name) {
  for (const auto& [entry, entry_name] : table) {
    if (entry_name == name) return entry;
  }
  return std::nullopt;
}

}  // namespace

std::string_view to_string(RobotMode mode) { return name_of(kRobotModeNames, mode); }
std::string_view to_string(SafetyStatus status) { return name_of(kSafetyStatusNames, status); }
std::string_view to_string(ProgramState state) { return name_of(kProgramStateNames, state); }

std::optional<RobotMode> robot_mode_from_string(std::string_view name) {
  return value_of(kRobotModeNames, name);
}
std::optional<SafetyStatus> safety_status_from_string(std::string_view name) {
  return value_of(kSafetyStatusNames, name);
}
std::optional<ProgramState> program_state_from_string(std::string_view name) {
  return value_of(kProgramStateNames, name);
}

}  // namespace testbed::protocols::dashboard
