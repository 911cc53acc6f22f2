// Dashboard Server reply lines as UR's "Dashboard Server e-Series / CB-Series, port 29999"
// articles print them, and lines that are not.
#include <gtest/gtest.h>

#include "protocols/dashboard/modes.h"
#include "protocols/dashboard/replies.h"

namespace testbed::protocols::dashboard {
namespace {

TEST(DashboardModes, NumbersAreThoseOfRtde) {
  EXPECT_EQ(static_cast<int>(RobotMode::NO_CONTROLLER), -1);
  EXPECT_EQ(static_cast<int>(RobotMode::POWER_OFF), 3);
  EXPECT_EQ(static_cast<int>(RobotMode::RUNNING), 7);
  EXPECT_EQ(static_cast<int>(SafetyStatus::NORMAL), 1);
  EXPECT_EQ(static_cast<int>(SafetyStatus::PROTECTIVE_STOP), 3);
  EXPECT_EQ(static_cast<int>(SafetyStatus::FAULT), 9);
  EXPECT_EQ(static_cast<int>(SafetyStatus::SYSTEM_THREE_POSITION_ENABLING_STOP), 11);
}

TEST(DashboardModes, EveryNameRoundTrips) {
  for (int m = -1; m <= 7; ++m) {
    const auto mode = static_cast<RobotMode>(m);
    EXPECT_EQ(robot_mode_from_string(to_string(mode)), mode) << m;
  }
  for (int s = 1; s <= 11; ++s) {
    const auto status = static_cast<SafetyStatus>(s);
    EXPECT_EQ(safety_status_from_string(to_string(status)), status) << s;
  }
  for (const auto state : {ProgramState::STOPPED, ProgramState::PLAYING, ProgramState::PAUSED}) {
    EXPECT_EQ(program_state_from_string(to_string(state)), state);
  }
  EXPECT_EQ(to_string(SafetyStatus::ROBOT_EMERGENCY_STOP), "ROBOT_EMERGENCY_STOP");
  EXPECT_EQ(robot_mode_from_string("running"), std::nullopt);  // the server prints upper case
  EXPECT_EQ(robot_mode_from_string(""), std::nullopt);
}

// Every mode with its number and the word the Dashboard Server prints, written out from UR's
// RTDE guide (robot_mode, safety_status) and the Dashboard Server articles, not from our
// tables: each line is parsed, and each value printed, against them.
TEST(DashboardModes, EveryModeAsTheManualsPrintIt) {
  const std::pair<int, const char*> robot_modes[] = {
      {-1, "NO_CONTROLLER"}, {0, "DISCONNECTED"}, {1, "CONFIRM_SAFETY"},
      {2, "BOOTING"},        {3, "POWER_OFF"},    {4, "POWER_ON"},
      {5, "IDLE"},           {6, "BACKDRIVE"},    {7, "RUNNING"}};
  for (const auto& [number, word] : robot_modes) {
    const std::string line = std::string("Robotmode: ") + word;
    const auto parsed = parse_robotmode_reply(line);
    ASSERT_TRUE(parsed.has_value()) << line;
    EXPECT_EQ(static_cast<int>(*parsed), number) << line;
    EXPECT_EQ(robotmode_reply(static_cast<RobotMode>(number)), line);
  }
  const std::pair<int, const char*> safety[] = {{1, "NORMAL"},
                                                {2, "REDUCED"},
                                                {3, "PROTECTIVE_STOP"},
                                                {4, "RECOVERY"},
                                                {5, "SAFEGUARD_STOP"},
                                                {6, "SYSTEM_EMERGENCY_STOP"},
                                                {7, "ROBOT_EMERGENCY_STOP"},
                                                {8, "VIOLATION"},
                                                {9, "FAULT"},
                                                {10, "AUTOMATIC_MODE_SAFEGUARD_STOP"},
                                                {11, "SYSTEM_THREE_POSITION_ENABLING_STOP"}};
  for (const auto& [number, word] : safety) {
    const std::string status_line = std::string("Safetystatus: ") + word;
    const auto status = parse_safetystatus_reply(status_line);
    ASSERT_TRUE(status.has_value()) << status_line;
    EXPECT_EQ(static_cast<int>(*status), number) << status_line;
    EXPECT_EQ(safetystatus_reply(static_cast<SafetyStatus>(number)), status_line);
  }
  // The older `safetymode` (CB3, e-Series before 5.4) has the first nine.
  for (int i = 0; i < 9; ++i) {
    const std::string line = std::string("Safetymode: ") + safety[i].second;
    const auto mode = parse_safetymode_reply(line);
    ASSERT_TRUE(mode.has_value()) << line;
    EXPECT_EQ(static_cast<int>(*mode), safety[i].first) << line;
  }
  // `programState`: the state word, a space, the loaded program's file name.
  const std::pair<ProgramState, const char*> program[] = {{ProgramState::STOPPED, "STOPPED"},
                                                          {ProgramState::PLAYING, "PLAYING"},
                                                          {ProgramState::PAUSED, "PAUSED"}};
  for (const auto& [state, word] : program) {
    const std::string line = std::string(word) + " /programs/draw.urp";
    const auto parsed = parse_program_state_reply(line);
    ASSERT_TRUE(parsed.has_value()) << line;
    EXPECT_EQ(parsed->state, state) << line;
    EXPECT_EQ(parsed->program_name, "/programs/draw.urp");
    EXPECT_EQ(program_state_reply(state, "/programs/draw.urp"), line);
  }
}

TEST(DashboardReplies, FormattersPrintTheManualsLines) {
  EXPECT_EQ(kWelcomeLine, "Connected: Universal Robots Dashboard Server");
  EXPECT_EQ(robotmode_reply(RobotMode::RUNNING), "Robotmode: RUNNING");
  EXPECT_EQ(safetystatus_reply(SafetyStatus::NORMAL), "Safetystatus: NORMAL");
  EXPECT_EQ(safetymode_reply(SafetyStatus::PROTECTIVE_STOP), "Safetymode: PROTECTIVE_STOP");
  EXPECT_EQ(running_reply(true), "Program running: true");
  EXPECT_EQ(program_state_reply(ProgramState::STOPPED, "<unnamed>"), "STOPPED <unnamed>");
}

TEST(DashboardReplies, ParsesStateReplies) {
  EXPECT_EQ(parse_robotmode_reply("Robotmode: RUNNING"), RobotMode::RUNNING);
  EXPECT_EQ(parse_robotmode_reply("Robotmode: POWER_OFF\r\n"), RobotMode::POWER_OFF);
  EXPECT_EQ(parse_safetystatus_reply("Safetystatus: NORMAL"), SafetyStatus::NORMAL);
  EXPECT_EQ(parse_safetystatus_reply("Safetystatus: SYSTEM_THREE_POSITION_ENABLING_STOP"),
            SafetyStatus::SYSTEM_THREE_POSITION_ENABLING_STOP);
  EXPECT_EQ(parse_safetymode_reply("Safetymode: PROTECTIVE_STOP"), SafetyStatus::PROTECTIVE_STOP);
  EXPECT_EQ(parse_remote_control_reply("true"), true);
  EXPECT_EQ(parse_remote_control_reply("false\n"), false);
  EXPECT_EQ(parse_running_reply("Program running: true"), true);
  EXPECT_EQ(parse_running_reply("Program running: false"), false);
  EXPECT_EQ(parse_running_reply("Robot running: True"), true);
  EXPECT_EQ(parse_running_reply("Robot running: False"), false);
}

TEST(DashboardReplies, RejectsMalformedStateReplies) {
  EXPECT_EQ(parse_robotmode_reply(""), std::nullopt);
  EXPECT_EQ(parse_robotmode_reply("Robotmode:"), std::nullopt);
  EXPECT_EQ(parse_robotmode_reply("Robotmode: FLYING"), std::nullopt);
  EXPECT_EQ(parse_robotmode_reply("robotmode: RUNNING"), std::nullopt);
  EXPECT_EQ(parse_robotmode_reply("Safetystatus: NORMAL"), std::nullopt);
  EXPECT_EQ(parse_safetystatus_reply("Safetymode: NORMAL"), std::nullopt);
  EXPECT_EQ(parse_remote_control_reply("yes"), std::nullopt);
  EXPECT_EQ(parse_running_reply("Program running: maybe"), std::nullopt);
  EXPECT_EQ(parse_running_reply("Program running: True"), std::nullopt);
  EXPECT_EQ(parse_running_reply("Robot running: true"), std::nullopt);
  EXPECT_EQ(parse_running_reply("could not understand: 'running'"), std::nullopt);
}

TEST(DashboardReplies, ParsesProgramState) {
  const auto playing = parse_program_state_reply("PLAYING prog.urp");
  ASSERT_TRUE(playing);
  EXPECT_EQ(playing->state, ProgramState::PLAYING);
  EXPECT_EQ(playing->program_name, "prog.urp");
  const auto unnamed = parse_program_state_reply("STOPPED <unnamed>");
  ASSERT_TRUE(unnamed);
  EXPECT_EQ(unnamed->state, ProgramState::STOPPED);
  EXPECT_EQ(unnamed->program_name, "<unnamed>");
  EXPECT_EQ(parse_program_state_reply("PLAYING"), std::nullopt);
  EXPECT_EQ(parse_program_state_reply("PLAYING "), std::nullopt);
  EXPECT_EQ(parse_program_state_reply("RUNNING prog.urp"), std::nullopt);
  EXPECT_EQ(parse_program_state_reply(""), std::nullopt);
}

TEST(DashboardReplies, ParsesPolyscopeVersion) {
  const auto e_series = parse_polyscope_version_reply("URSoftware 5.11.1.108318 (Nov 19 2021)");
  ASSERT_TRUE(e_series);
  EXPECT_EQ(e_series->major, 5);
  EXPECT_EQ(e_series->minor, 11);
  EXPECT_EQ(e_series->bugfix, 1);
  EXPECT_EQ(e_series->build, 108318);
  const auto cb3 = parse_polyscope_version_reply("URSoftware 3.15.7.106331 (Nov 02 2021)\r");
  ASSERT_TRUE(cb3);
  EXPECT_EQ(cb3->major, 3);
  EXPECT_EQ(cb3->build, 106331);
  const auto no_build = parse_polyscope_version_reply("URSoftware 3.4.5");
  ASSERT_TRUE(no_build);
  EXPECT_EQ(no_build->bugfix, 5);
  EXPECT_EQ(no_build->build, 0);
}

TEST(DashboardReplies, RejectsMalformedPolyscopeVersion) {
  for (const char* line : {"", "URSoftware", "URSoftware ", "URSoftware 5", "URSoftware 5.11",
                           "URSoftware 5..1.2", "URSoftware 5.11.1.108318.7", "URSoftware -5.11.1",
                           "URSoftware 5.11.1.x", "URSoftware 5.11.1.108318 Nov 19 2021",
                           "URSoftware 99999999999.1.1", "Polyscope 5.11.1.108318 (Nov 19 2021)"}) {
    EXPECT_EQ(parse_polyscope_version_reply(line), std::nullopt) << line;
  }
}

TEST(DashboardReplies, TellsSuccessRepliesFromFailures) {
  EXPECT_TRUE(is_success_reply(ActionCommand::power_on, "Powering on"));
  EXPECT_TRUE(is_success_reply(ActionCommand::brake_release, "Brake releasing\n"));
  EXPECT_TRUE(is_success_reply(ActionCommand::unlock_protective_stop, "Protective stop releasing"));
  EXPECT_TRUE(is_success_reply(ActionCommand::stop, "Stopped"));
  EXPECT_TRUE(is_success_reply(ActionCommand::play, "Starting program"));
  EXPECT_TRUE(is_success_reply(ActionCommand::load, "Loading program: /programs/prog.urp"));
  EXPECT_FALSE(is_success_reply(ActionCommand::play, "Failed to execute: play"));
  EXPECT_FALSE(is_success_reply(ActionCommand::stop, "Failed to execute: stop"));
  EXPECT_FALSE(is_success_reply(ActionCommand::load, "File not found: prog.urp"));
  EXPECT_FALSE(is_success_reply(ActionCommand::load, "Error while loading program: prog.urp"));
  EXPECT_FALSE(is_success_reply(ActionCommand::load, "Loading program: "));
  EXPECT_FALSE(is_success_reply(
      ActionCommand::unlock_protective_stop,
      "Cannot unlock protective stop until 5s after occurrence. Always inspect cause of "
      "protective stop before unlocking"));
  EXPECT_FALSE(is_success_reply(ActionCommand::power_on, "Starting program"));
}

}  // namespace
}  // namespace testbed::protocols::dashboard
