#include "virtual/ur/dashboard_logic.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <system_error>

#include "protocols/dashboard/replies.h"

namespace testbed::virtual_peer::ur {

using dashboard::ProgramState;
using dashboard::RobotMode;
using dashboard::SafetyStatus;

// Which robots know a command: UR's articles list some for e-Series only (e.g. safetystatus,
// is in remote control, operational mode) and some for CB3 only (user roles). A robot that
// does not know a command answers it like any unknown text.
enum class Series { both, e_series_only, cb3_only };

// e-Series in Local control refuses the commands that act on the robot; queries still answer.
enum class Access { query, action };

struct DashboardLogic::Command {
  std::string_view name;
  bool takes_argument;  // "load <file>": the rest of the line after one space
  Series series;
  Access access;
  std::string (DashboardLogic::*reply)(std::string_view argument, double now_s);
};

// Longer names before the names they start with ("load installation" before "load").
const std::vector<DashboardLogic::Command>& DashboardLogic::commands() {
  using D = DashboardLogic;
  static const std::vector<Command> table{
      {"load installation", true, Series::both, Access::action, &D::load_installation},
      {"load", true, Series::both, Access::action, &D::load_program},
      {"play", false, Series::both, Access::action, &D::play},
      {"stop", false, Series::both, Access::action, &D::stop},
      {"pause", false, Series::both, Access::action, &D::pause},
      {"quit", false, Series::both, Access::query, &D::quit},
      {"shutdown", false, Series::both, Access::action, &D::shutdown},
      {"running", false, Series::both, Access::query, &D::running},
      {"robotmode", false, Series::both, Access::query, &D::robotmode},
      {"get loaded program", false, Series::both, Access::query, &D::get_loaded_program},
      {"popup", true, Series::both, Access::query, &D::popup},
      {"close popup", false, Series::both, Access::query, &D::close_popup},
      {"addToLog", true, Series::both, Access::query, &D::add_to_log},
      {"isProgramSaved", false, Series::both, Access::query, &D::is_program_saved},
      {"programState", false, Series::both, Access::query, &D::program_state},
      {"PolyscopeVersion", false, Series::both, Access::query, &D::polyscope_version},
      {"version", false, Series::e_series_only, Access::query, &D::version},
      {"set operational mode", true, Series::e_series_only, Access::query,
       &D::set_operational_mode},
      {"get operational mode", false, Series::e_series_only, Access::query,
       &D::get_operational_mode},
      {"clear operational mode", false, Series::e_series_only, Access::query,
       &D::clear_operational_mode},
      {"power on", false, Series::both, Access::action, &D::power_on},
      {"power off", false, Series::both, Access::action, &D::power_off_command},
      {"brake release", false, Series::both, Access::action, &D::brake_release},
      {"safetystatus", false, Series::e_series_only, Access::query, &D::safetystatus},
      {"safetymode", false, Series::both, Access::query, &D::safetymode},
      {"unlock protective stop", false, Series::both, Access::action, &D::unlock_protective_stop},
      {"close safety popup", false, Series::both, Access::query, &D::close_safety_popup},
      {"restart safety", false, Series::both, Access::action, &D::restart_safety},
      {"get robot model", false, Series::both, Access::query, &D::get_robot_model},
      {"get serial number", false, Series::both, Access::query, &D::get_serial_number},
      {"is in remote control", false, Series::e_series_only, Access::query,
       &D::is_in_remote_control},
      {"generate flight report", true, Series::both, Access::query, &D::generate_flight_report},
      {"generate support file", true, Series::both, Access::query, &D::generate_support_file},
      {"saveLog", false, Series::both, Access::query, &D::save_log},
      {"getUserRole", false, Series::cb3_only, Access::query, &D::get_user_role},
      {"get user role", false, Series::cb3_only, Access::query, &D::get_user_role},
      {"setUserRole", true, Series::cb3_only, Access::query, &D::set_user_role},
  };
  return table;
}

namespace {

std::string_view trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) {
    text.remove_suffix(1);
  }
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) {
    text.remove_prefix(1);
  }
  return text;
}

std::string lowercase(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string uppercase(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// The argument of `line` for a command that takes one, or nullopt when `line` is another
// command.
std::optional<std::string_view> argument_of(std::string_view line, std::string_view name,
                                            bool takes_argument) {
  if (line == name) return std::string_view{};
  if (!takes_argument || !line.starts_with(name) || line.size() <= name.size() ||
      line[name.size()] != ' ') {
    return std::nullopt;
  }
  return trim(line.substr(name.size() + 1));
}

}  // namespace

DashboardLogic::DashboardLogic(UrControllerStatus& status, std::filesystem::path programs_dir)
    : status_(status),
      programs_dir_(std::move(programs_dir)),
      remote_at_connect_(status.remote_control) {}

bool DashboardLogic::remote_control_allowed() const {
  // The server decides when the connection opens: one opened in Local mode keeps refusing
  // after the switch to Remote, hence "reconnect" in the refusal. CB3 has no such mode.
  return !status_.e_series || (status_.remote_control && remote_at_connect_);
}

std::string DashboardLogic::handle(std::string_view line, double now_s) {
  advance(now_s);
  const std::string_view command_line = trim(line);
  for (const Command& command : commands()) {
    const auto argument = argument_of(command_line, command.name, command.takes_argument);
    if (!argument) continue;
    const bool known = command.series == Series::both ||
                       (command.series == Series::e_series_only) == status_.e_series;
    if (!known) break;
    if (command.access == Access::action && !remote_control_allowed()) {
      return "Command is not allowed due to safety reasons, please switch robot to Remote "
             "Control mode and reconnect to port 29999.";
    }
    return (this->*command.reply)(*argument, now_s);
  }
  // The robot quotes the whole line back.
  return "could not understand: '" + std::string(command_line) + "'";
}

void DashboardLogic::advance(double now_s) {
  while (!schedule_.empty() && schedule_.front().at_s <= now_s) {
    status_.robot_mode = schedule_.front().mode;
    schedule_.erase(schedule_.begin());
  }
}

void DashboardLogic::schedule_mode(double at_s, RobotMode mode) {
  const ScheduledMode entry{at_s, mode};
  schedule_.insert(std::upper_bound(schedule_.begin(), schedule_.end(), entry,
                                    [](const ScheduledMode& a, const ScheduledMode& b) {
                                      return a.at_s < b.at_s;
                                    }),
                   entry);
}

// --- fault injection -------------------------------------------------------------------------

void DashboardLogic::protective_stop(double now_s) {
  // The arm stops and holds; a playing program is paused and may be resumed by play after the
  // stop is unlocked.
  status_.safety_status = SafetyStatus::PROTECTIVE_STOP;
  status_.protective_stop_time_s = now_s;
  if (status_.program_state == ProgramState::PLAYING) status_.program_state = ProgramState::PAUSED;
}

void DashboardLogic::emergency_stop() {
  power_off();
  status_.safety_status = SafetyStatus::ROBOT_EMERGENCY_STOP;
}

void DashboardLogic::release_emergency_stop() {
  if (status_.safety_status == SafetyStatus::ROBOT_EMERGENCY_STOP ||
      status_.safety_status == SafetyStatus::SYSTEM_EMERGENCY_STOP) {
    status_.safety_status = SafetyStatus::NORMAL;
  }
}

void DashboardLogic::power_off() {
  schedule_.clear();
  status_.robot_mode = RobotMode::POWER_OFF;
  status_.program_state = ProgramState::STOPPED;
}

// --- programs --------------------------------------------------------------------------------

std::string DashboardLogic::find_robot_file(std::string_view file) const {
  // Clients name programs relative to /programs or by the robot's absolute path.
  // A Linux file name cannot hold a NUL, so such a name names no file. It must be refused here:
  // the file-system call would read the name only up to the NUL and find another file.
  if (file.find('\0') != std::string_view::npos) return "";
  std::string_view relative = file;
  if (relative.starts_with("/programs/")) relative.remove_prefix(10);
  while (relative.starts_with('/')) relative.remove_prefix(1);
  const std::filesystem::path path(relative);
  if (relative.empty() ||
      std::any_of(path.begin(), path.end(), [](const auto& part) { return part == ".."; })) {
    return "";  // never outside the programs folder
  }
  std::error_code error;
  if (!std::filesystem::is_regular_file(programs_dir_ / path, error)) return "";
  return "/programs/" + path.generic_string();
}

std::string DashboardLogic::loaded_program_name() const {
  if (status_.loaded_program.empty()) return "<unnamed>";
  return std::filesystem::path(status_.loaded_program).filename().string();
}

std::string DashboardLogic::load_program(std::string_view file, double) {
  if (status_.program_state != ProgramState::STOPPED) {
    return "Error while loading program: " + std::string(file);
  }
  const std::string robot_path = find_robot_file(file);
  if (robot_path.empty()) return "File not found: " + std::string(file);
  status_.loaded_program = robot_path;
  status_.program_saved = true;
  return "Loading program: " + robot_path;
}

std::string DashboardLogic::load_installation(std::string_view file, double) {
  const std::string robot_path = find_robot_file(file);
  if (robot_path.empty()) return "File not found: " + std::string(file);
  status_.loaded_installation = robot_path;
  return "Loading installation: " + robot_path;
}

std::string DashboardLogic::play(std::string_view, double) {
  // "Starts program, if any program is loaded and robot is ready."
  const bool ready = !status_.loaded_program.empty() && status_.robot_mode == RobotMode::RUNNING &&
                     status_.safety_status == SafetyStatus::NORMAL;
  if (!ready) return "Failed to execute: play";
  status_.program_state = ProgramState::PLAYING;
  return "Starting program";
}

std::string DashboardLogic::stop(std::string_view, double) {
  if (status_.loaded_program.empty()) return "Failed to execute: stop";
  status_.program_state = ProgramState::STOPPED;
  return "Stopped";
}

std::string DashboardLogic::pause(std::string_view, double) {
  if (status_.program_state != ProgramState::PLAYING) return "Failed to execute: pause";
  status_.program_state = ProgramState::PAUSED;
  return "Pausing program";
}

std::string DashboardLogic::running(std::string_view, double) {
  return dashboard::running_reply(status_.program_state == ProgramState::PLAYING);
}

std::string DashboardLogic::get_loaded_program(std::string_view, double) {
  if (status_.loaded_program.empty()) return "No program loaded";
  return "Loaded program: " + status_.loaded_program;
}

std::string DashboardLogic::is_program_saved(std::string_view, double) {
  return std::string(status_.program_saved ? "true " : "false ") + loaded_program_name();
}

std::string DashboardLogic::program_state(std::string_view, double) {
  return dashboard::program_state_reply(status_.program_state, loaded_program_name());
}

// --- connection, pendant, logs ---------------------------------------------------------------

std::string DashboardLogic::quit(std::string_view, double) {
  quit_requested_ = true;
  return "Disconnected";
}

std::string DashboardLogic::shutdown(std::string_view, double) {
  power_off();
  return "Shutting down";
}

std::string DashboardLogic::popup(std::string_view text, double) {
  status_.popup_text = std::string(text);
  return "showing popup";
}

std::string DashboardLogic::close_popup(std::string_view, double) {
  status_.popup_text.clear();
  return "closing popup";
}

std::string DashboardLogic::add_to_log(std::string_view message, double) {
  if (message.empty()) return "No log message to add";
  status_.log_messages.emplace_back(message);
  return "Added log message";
}

std::string DashboardLogic::save_log(std::string_view, double) { return "Log saved to disk"; }

std::string DashboardLogic::generate_flight_report(std::string_view report_type, double) {
  return "Generating flight report: " + std::string(report_type);
}

std::string DashboardLogic::generate_support_file(std::string_view folder, double) {
  return "Generating support file: " + std::string(folder);
}

// --- versions and identity -------------------------------------------------------------------

std::string DashboardLogic::polyscope_version(std::string_view, double) {
  return "URSoftware " + status_.polyscope_version + " (" + status_.polyscope_build_date + ")";
}

std::string DashboardLogic::version(std::string_view, double) { return status_.polyscope_version; }

std::string DashboardLogic::get_robot_model(std::string_view, double) {
  return status_.robot_model;
}

std::string DashboardLogic::get_serial_number(std::string_view, double) {
  return status_.serial_number;
}

std::string DashboardLogic::is_in_remote_control(std::string_view, double) {
  return status_.remote_control ? "true" : "false";
}

// --- operational mode (e-Series) and user role (CB3) -----------------------------------------

std::string DashboardLogic::set_operational_mode(std::string_view mode, double) {
  const std::string name = uppercase(mode);
  if (name != "MANUAL" && name != "AUTOMATIC") {
    return "Failed setting operational mode: " + std::string(mode);
  }
  status_.operational_mode = name;
  // The mode is quoted back as the client wrote it (clients match their own spelling).
  return "Operational mode '" + std::string(mode) + "' is set";
}

std::string DashboardLogic::get_operational_mode(std::string_view, double) {
  return status_.operational_mode;
}

std::string DashboardLogic::clear_operational_mode(std::string_view, double) {
  // The pendant takes the mode back; the mode in force stays as it was. Upper case, as UR's
  // ROS driver expects ("... Current operational mode: 'MANUAL'.").
  return "No longer controlling the operational mode. Current operational mode: '" +
         status_.operational_mode + "'.";
}

std::string DashboardLogic::get_user_role(std::string_view, double) { return status_.user_role; }

std::string DashboardLogic::set_user_role(std::string_view role, double) {
  const std::string name = lowercase(role);
  const bool known = name == "programmer" || name == "operator" || name == "none" ||
                     name == "locked" || name == "restricted";
  if (!known) return "Failed setting user role: " + std::string(role);
  status_.user_role = uppercase(name);
  return "Setting user role: " + name;
}

// --- power, brakes, safety -------------------------------------------------------------------

std::string DashboardLogic::power_on(std::string_view, double now_s) {
  if (status_.robot_mode == RobotMode::POWER_OFF && status_.safety_status == SafetyStatus::NORMAL) {
    status_.robot_mode = RobotMode::BOOTING;
    schedule_mode(now_s + kBootTime_s, RobotMode::IDLE);
  }
  return "Powering on";
}

std::string DashboardLogic::power_off_command(std::string_view, double) {
  power_off();
  return "Powering off";
}

std::string DashboardLogic::brake_release(std::string_view, double now_s) {
  // From power off the robot powers on first, then releases the brakes.
  if (status_.safety_status != SafetyStatus::NORMAL) return "Brake releasing";
  if (status_.robot_mode == RobotMode::POWER_OFF) power_on({}, now_s);
  const bool booting = !schedule_.empty() || status_.robot_mode == RobotMode::BOOTING;
  if (status_.robot_mode == RobotMode::IDLE || booting) {
    const double idle_at = schedule_.empty() ? now_s : schedule_.back().at_s;
    schedule_mode(std::max(now_s, idle_at) + kBrakeReleaseTime_s, RobotMode::RUNNING);
  }
  return "Brake releasing";
}

std::string DashboardLogic::robotmode(std::string_view, double) {
  return dashboard::robotmode_reply(status_.robot_mode);
}

std::string DashboardLogic::safetystatus(std::string_view, double) {
  return dashboard::safetystatus_reply(status_.safety_status);
}

std::string DashboardLogic::safetymode(std::string_view, double) {
  // safetymode predates the two e-Series safeguard stops; it names them SAFEGUARD_STOP.
  SafetyStatus mode = status_.safety_status;
  if (mode == SafetyStatus::AUTOMATIC_MODE_SAFEGUARD_STOP ||
      mode == SafetyStatus::SYSTEM_THREE_POSITION_ENABLING_STOP) {
    mode = SafetyStatus::SAFEGUARD_STOP;
  }
  return dashboard::safetymode_reply(mode);
}

std::string DashboardLogic::unlock_protective_stop(std::string_view, double now_s) {
  if (status_.safety_status != SafetyStatus::PROTECTIVE_STOP) {
    return "Failed to execute: unlock protective stop";
  }
  if (now_s - status_.protective_stop_time_s < kProtectiveStopUnlockDelay_s) {
    return "Cannot unlock protective stop until 5s after occurrence. Always inspect cause of "
           "protective stop before unlocking";
  }
  status_.safety_status = SafetyStatus::NORMAL;
  return "Protective stop releasing";
}

std::string DashboardLogic::close_safety_popup(std::string_view, double) {
  return "closing safety popup";
}

std::string DashboardLogic::restart_safety(std::string_view, double) {
  // Used after a fault or violation: the safety system restarts with the robot powered off.
  power_off();
  status_.safety_status = SafetyStatus::NORMAL;
  return "Restarting safety";
}

}  // namespace testbed::virtual_peer::ur
