#include "protocols/dashboard/replies.h"

#include <charconv>

namespace testbed::protocols::dashboard {
namespace {

constexpr std::string_view kRobotmodePrefix = "Robotmode: ";
constexpr std::string_view kSafetystatusPrefix = "Safetystatus: ";
constexpr std::string_view kSafetymodePrefix = "Safetymode: ";
constexpr std::string_view kRunningPrefix = "Program running: ";
// The CB-Series article still lists this older form, with capitalised words.
constexpr std::string_view kLegacyRunningPrefix = "Robot running: ";
constexpr std::string_view kPolyscopePrefix = "URSoftware ";

std::string_view trim_line_end(std::string_view line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n' || line.back() == ' ')) {
    line.remove_suffix(1);
  }
  return line;
}

// The rest of `line` after `prefix`, or nullopt when the line does not start with it.
std::optional<std::string_view> after_prefix(std::string_view line, std::string_view prefix) {
  line = trim_line_end(line);
  if (!line.starts_with(prefix)) return std::nullopt;
  return line.substr(prefix.size());
}

std::optional<bool> parse_true_false(std::string_view word) {
  if (word == "true") return true;
  if (word == "false") return false;
  return std::nullopt;
}

// A non-negative decimal int that is the whole of `text`.
std::optional<int> parse_whole_int(std::string_view text) {
  if (text.empty()) return std::nullopt;
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < 0) return std::nullopt;
  return value;
}

}  // namespace

std::string robotmode_reply(RobotMode mode) {
  return std::string(kRobotmodePrefix) + std::string(to_string(mode));
}

std::string safetystatus_reply(SafetyStatus status) {
  return std::string(kSafetystatusPrefix) + std::string(to_string(status));
}

std::string safetymode_reply(SafetyStatus status) {
  return std::string(kSafetymodePrefix) + std::string(to_string(status));
}

std::string running_reply(bool running) {
  return std::string(kRunningPrefix) + (running ? "true" : "false");
}

std::string program_state_reply(ProgramState state, std::string_view program_name) {
  return std::string(to_string(state)) + " " + std::string(program_name);
}

std::optional<RobotMode> parse_robotmode_reply(std::string_view line) {
  const auto rest = after_prefix(line, kRobotmodePrefix);
  if (!rest) return std::nullopt;
  return robot_mode_from_string(*rest);
}

std::optional<SafetyStatus> parse_safetystatus_reply(std::string_view line) {
  const auto rest = after_prefix(line, kSafetystatusPrefix);
  if (!rest) return std::nullopt;
  return safety_status_from_string(*rest);
}

std::optional<SafetyStatus> parse_safetymode_reply(std::string_view line) {
  const auto rest = after_prefix(line, kSafetymodePrefix);
  if (!rest) return std::nullopt;
  return safety_status_from_string(*rest);
}

std::optional<bool> parse_remote_control_reply(std::string_view line) {
  return parse_true_false(trim_line_end(line));
}

std::optional<bool> parse_running_reply(std::string_view line) {
  if (const auto rest = after_prefix(line, kRunningPrefix)) return parse_true_false(*rest);
  const auto legacy = after_prefix(line, kLegacyRunningPrefix);
  if (!legacy) return std::nullopt;
  if (*legacy == "True") return true;
  if (*legacy == "False") return false;
  return std::nullopt;
}

std::optional<ProgramStateReply> parse_program_state_reply(std::string_view line) {
  line = trim_line_end(line);
  const std::size_t space = line.find(' ');
  if (space == std::string_view::npos || space + 1 >= line.size()) return std::nullopt;
  const auto state = program_state_from_string(line.substr(0, space));
  if (!state) return std::nullopt;
  return ProgramStateReply{*state, std::string(line.substr(space + 1))};
}

std::optional<PolyscopeVersion> parse_polyscope_version_reply(std::string_view line) {
  const auto rest = after_prefix(line, kPolyscopePrefix);
  if (!rest) return std::nullopt;
  std::string_view version = *rest;
  const std::size_t space = version.find(' ');
  if (space != std::string_view::npos) {
    // Only a bracketed build date may follow the number.
    const std::string_view date = version.substr(space + 1);
    if (date.size() < 2 || date.front() != '(' || date.back() != ')') return std::nullopt;
    version = version.substr(0, space);
  }
  int parts[4] = {0, 0, 0, 0};
  int count = 0;
  while (true) {
    if (count == 4) return std::nullopt;  // more than major.minor.bugfix.build
    const std::size_t dot = version.find('.');
    const auto part = parse_whole_int(version.substr(0, dot));
    if (!part) return std::nullopt;
    parts[count++] = *part;
    if (dot == std::string_view::npos) break;
    version = version.substr(dot + 1);
  }
  if (count < 3) return std::nullopt;
  return PolyscopeVersion{parts[0], parts[1], parts[2], parts[3]};
}

bool is_success_reply(ActionCommand command, std::string_view line) {
  line = trim_line_end(line);
  switch (command) {
    case ActionCommand::power_on:
      return line == "Powering on";
    case ActionCommand::brake_release:
      return line == "Brake releasing";
    case ActionCommand::unlock_protective_stop:
      return line == "Protective stop releasing";
    case ActionCommand::stop:
      return line == "Stopped";
    case ActionCommand::play:
      return line == "Starting program";
    case ActionCommand::load:
      // "Loading program: <program.urp>"; the failures are "File not found: ..." and
      // "Error while loading program: ...".
      return line.starts_with("Loading program: ") && line.size() > 17;
  }
  return false;
}

}  // namespace testbed::protocols::dashboard
