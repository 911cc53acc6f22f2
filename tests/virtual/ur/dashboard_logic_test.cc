// The virtual UR dashboard server, one scripted session at a time, against the reply lines of
// UR's "Dashboard Server e-Series / CB-Series, port 29999" articles.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "virtual/ur/dashboard_logic.h"

namespace testbed::virtual_peer::ur {
namespace {

using dashboard::ProgramState;
using dashboard::RobotMode;
using dashboard::SafetyStatus;

// A programs folder with one program in it, removed after the test.
class DashboardLogicTest : public ::testing::Test {
 protected:
  void SetUp() override {
    programs_ = std::filesystem::temp_directory_path() /
                ("dashboard_logic_test_" + std::to_string(::getpid()) + "_" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(programs_);
    std::ofstream(programs_ / "prog.urp") << "<URProgram/>";
    std::ofstream(programs_ / "default.installation") << "<Installation/>";
  }
  void TearDown() override { std::filesystem::remove_all(programs_); }

  // Powers on and releases the brakes the way a client does, polling robotmode.
  void bring_to_running(DashboardLogic& logic) {
    EXPECT_EQ(logic.handle("power on", 0.0), "Powering on");
    EXPECT_EQ(logic.handle("robotmode", 0.1), "Robotmode: BOOTING");
    logic.advance(1.0);
    EXPECT_EQ(logic.handle("robotmode", 1.0), "Robotmode: IDLE");
    EXPECT_EQ(logic.handle("brake release", 1.0), "Brake releasing");
    EXPECT_EQ(logic.handle("robotmode", 1.1), "Robotmode: IDLE");
    logic.advance(2.0);
    EXPECT_EQ(logic.handle("robotmode", 2.0), "Robotmode: RUNNING");
  }

  std::filesystem::path programs_;
  UrControllerStatus status_;
};

TEST_F(DashboardLogicTest, ScriptedSessionFromPowerOffToPlayingAndProtectiveStop) {
  DashboardLogic logic(status_, programs_);
  EXPECT_EQ(logic.handle("robotmode", 0.0), "Robotmode: POWER_OFF");
  EXPECT_EQ(logic.handle("play", 0.0), "Failed to execute: play");  // nothing loaded, no power
  bring_to_running(logic);

  EXPECT_EQ(logic.handle("load missing.urp", 3.0), "File not found: missing.urp");
  EXPECT_EQ(logic.handle("programState", 3.0), "STOPPED <unnamed>");
  EXPECT_EQ(logic.handle("get loaded program", 3.0), "No program loaded");
  EXPECT_EQ(logic.handle("load prog.urp", 3.0), "Loading program: /programs/prog.urp");
  EXPECT_EQ(logic.handle("get loaded program", 3.0), "Loaded program: /programs/prog.urp");
  EXPECT_EQ(logic.handle("programState", 3.0), "STOPPED prog.urp");
  EXPECT_EQ(logic.handle("running", 3.0), "Program running: false");

  EXPECT_EQ(logic.handle("play", 4.0), "Starting program");
  EXPECT_EQ(logic.handle("programState", 4.0), "PLAYING prog.urp");
  EXPECT_EQ(logic.handle("running", 4.0), "Program running: true");
  EXPECT_EQ(status_.program_state, ProgramState::PLAYING);

  logic.protective_stop(5.0);
  EXPECT_EQ(logic.handle("safetystatus", 5.0), "Safetystatus: PROTECTIVE_STOP");
  EXPECT_EQ(logic.handle("safetymode", 5.0), "Safetymode: PROTECTIVE_STOP");
  EXPECT_EQ(logic.handle("programState", 5.0), "PAUSED prog.urp");
  EXPECT_EQ(logic.handle("play", 5.5), "Failed to execute: play");
  EXPECT_EQ(logic.handle("unlock protective stop", 6.0),
            "Cannot unlock protective stop until 5s after occurrence. Always inspect cause of "
            "protective stop before unlocking");
  EXPECT_EQ(logic.handle("unlock protective stop", 10.0), "Protective stop releasing");
  EXPECT_EQ(logic.handle("safetystatus", 10.0), "Safetystatus: NORMAL");
  EXPECT_EQ(logic.handle("close safety popup", 10.0), "closing safety popup");
  EXPECT_EQ(logic.handle("play", 10.5), "Starting program");  // resumes the paused program
  EXPECT_EQ(logic.handle("programState", 10.5), "PLAYING prog.urp");

  EXPECT_EQ(logic.handle("pause", 11.0), "Pausing program");
  EXPECT_EQ(logic.handle("programState", 11.0), "PAUSED prog.urp");
  EXPECT_EQ(logic.handle("stop", 12.0), "Stopped");
  EXPECT_EQ(logic.handle("programState", 12.0), "STOPPED prog.urp");
  EXPECT_FALSE(logic.quit_requested());
  EXPECT_EQ(logic.handle("quit", 13.0), "Disconnected");
  EXPECT_TRUE(logic.quit_requested());
}

TEST_F(DashboardLogicTest, PowerOffStopsTheProgram) {
  DashboardLogic logic(status_, programs_);
  bring_to_running(logic);
  logic.handle("load prog.urp", 3.0);
  ASSERT_EQ(logic.handle("play", 3.0), "Starting program");
  EXPECT_EQ(logic.handle("power off", 4.0), "Powering off");
  EXPECT_EQ(logic.handle("robotmode", 4.0), "Robotmode: POWER_OFF");
  EXPECT_EQ(logic.handle("running", 4.0), "Program running: false");
  EXPECT_EQ(logic.handle("play", 4.0), "Failed to execute: play");
}

TEST_F(DashboardLogicTest, BrakeReleaseFromPowerOffGoesThroughBooting) {
  DashboardLogic logic(status_, programs_);
  EXPECT_EQ(logic.handle("brake release", 0.0), "Brake releasing");
  EXPECT_EQ(logic.handle("robotmode", 0.0), "Robotmode: BOOTING");
  logic.advance(DashboardLogic::kBootTime_s);
  EXPECT_EQ(logic.handle("robotmode", DashboardLogic::kBootTime_s), "Robotmode: IDLE");
  logic.advance(5.0);
  EXPECT_EQ(logic.handle("robotmode", 5.0), "Robotmode: RUNNING");
}

TEST_F(DashboardLogicTest, EmergencyStopPowersOffUntilReleasedAndPoweredOn) {
  DashboardLogic logic(status_, programs_);
  bring_to_running(logic);
  logic.emergency_stop();
  EXPECT_EQ(logic.handle("safetystatus", 3.0), "Safetystatus: ROBOT_EMERGENCY_STOP");
  EXPECT_EQ(logic.handle("robotmode", 3.0), "Robotmode: POWER_OFF");
  logic.handle("power on", 3.0);
  EXPECT_EQ(logic.handle("robotmode", 3.0), "Robotmode: POWER_OFF");  // e-stop still pressed
  logic.release_emergency_stop();
  logic.handle("power on", 4.0);
  EXPECT_EQ(logic.handle("robotmode", 4.0), "Robotmode: BOOTING");
  EXPECT_EQ(logic.handle("unlock protective stop", 4.0),
            "Failed to execute: unlock protective stop");
}

TEST_F(DashboardLogicTest, LoadRefusesPathsOutsideThePrograms) {
  DashboardLogic logic(status_, programs_);
  EXPECT_EQ(logic.handle("load /programs/prog.urp", 0.0), "Loading program: /programs/prog.urp");
  EXPECT_EQ(logic.handle("load ../prog.urp", 0.0), "File not found: ../prog.urp");
  EXPECT_EQ(logic.handle("load", 0.0), "File not found: ");
  // A NUL ends the name for the file system, so "prog.urp" would be found under another name
  // (the dashboard fuzzer's find: the loaded program then had no name, and programState no
  // reply a client could parse).
  using namespace std::string_literals;
  EXPECT_EQ(logic.handle("load prog.urp\0/x/"s, 0.0), "File not found: prog.urp\0/x/"s);
  EXPECT_EQ(logic.handle("programState", 0.0), "STOPPED prog.urp");
  EXPECT_EQ(logic.handle("load installation default.installation", 0.0),
            "Loading installation: /programs/default.installation");
  EXPECT_EQ(logic.handle("load installation nope.installation", 0.0),
            "File not found: nope.installation");
}

TEST_F(DashboardLogicTest, InformationCommands) {
  DashboardLogic logic(status_, programs_);
  EXPECT_EQ(logic.handle("PolyscopeVersion", 0.0), "URSoftware 5.11.1.108318 (Nov 19 2021)");
  EXPECT_EQ(logic.handle("version", 0.0), "5.11.1.108318");
  EXPECT_EQ(logic.handle("get robot model", 0.0), "UR5");
  EXPECT_EQ(logic.handle("get serial number", 0.0), "20185500001");
  EXPECT_EQ(logic.handle("is in remote control", 0.0), "true");
  status_.remote_control = false;
  EXPECT_EQ(logic.handle("is in remote control", 0.0), "false");
  status_.remote_control = true;
  EXPECT_EQ(logic.handle("isProgramSaved", 0.0), "true <unnamed>");
  EXPECT_EQ(logic.handle("popup hello there", 0.0), "showing popup");
  EXPECT_EQ(status_.popup_text, "hello there");
  EXPECT_EQ(logic.handle("close popup", 0.0), "closing popup");
  EXPECT_EQ(logic.handle("addToLog calibration done", 0.0), "Added log message");
  EXPECT_EQ(logic.handle("addToLog", 0.0), "No log message to add");
  EXPECT_EQ(status_.log_messages, (std::vector<std::string>{"calibration done"}));
  EXPECT_EQ(logic.handle("saveLog", 0.0), "Log saved to disk");
  EXPECT_EQ(logic.handle("restart safety", 0.0), "Restarting safety");
  EXPECT_EQ(logic.handle("shutdown", 0.0), "Shutting down");
  EXPECT_EQ(logic.handle("running\r", 0.0), "Program running: false");  // "\r\n" clients
}

TEST_F(DashboardLogicTest, LocalControlRefusesActionsUntilReconnectedInRemote) {
  const std::string refusal =
      "Command is not allowed due to safety reasons, please switch robot to Remote Control mode "
      "and reconnect to port 29999.";
  status_.remote_control = false;
  DashboardLogic local(status_, programs_);
  EXPECT_EQ(local.handle("power on", 0.0), refusal);
  EXPECT_EQ(local.handle("load prog.urp", 0.0), refusal);
  EXPECT_EQ(local.handle("robotmode", 0.0), "Robotmode: POWER_OFF");  // queries still answer
  EXPECT_EQ(local.handle("is in remote control", 0.0), "false");
  status_.remote_control = true;
  EXPECT_EQ(local.handle("power on", 0.0), refusal);  // this connection was opened in Local
  DashboardLogic reconnected(status_, programs_);
  EXPECT_EQ(reconnected.handle("power on", 0.0), "Powering on");
  status_.remote_control = false;
  EXPECT_EQ(reconnected.handle("power off", 0.0), refusal);  // switched to Local meanwhile
}

TEST_F(DashboardLogicTest, Cb3HasNoLocalControlMode) {
  status_.e_series = false;
  status_.remote_control = false;
  DashboardLogic logic(status_, programs_);
  EXPECT_EQ(logic.handle("power on", 0.0), "Powering on");
}

TEST_F(DashboardLogicTest, OperationalModeOnESeries) {
  DashboardLogic logic(status_, programs_);
  EXPECT_EQ(logic.handle("get operational mode", 0.0), "NONE");
  EXPECT_EQ(logic.handle("set operational mode manual", 0.0), "Operational mode 'manual' is set");
  EXPECT_EQ(logic.handle("get operational mode", 0.0), "MANUAL");
  EXPECT_EQ(logic.handle("set operational mode sideways", 0.0),
            "Failed setting operational mode: sideways");
  EXPECT_EQ(logic.handle("clear operational mode", 0.0),
            "No longer controlling the operational mode. Current operational mode: 'MANUAL'.");
  EXPECT_EQ(logic.handle("set operational mode AUTOMATIC", 0.0),
            "Operational mode 'AUTOMATIC' is set");
  EXPECT_EQ(logic.handle("get operational mode", 0.0), "AUTOMATIC");
  EXPECT_EQ(logic.handle("getUserRole", 0.0), "could not understand: 'getUserRole'");
}

TEST_F(DashboardLogicTest, Cb3KnowsUserRolesButNotESeriesCommands) {
  status_.e_series = false;
  status_.polyscope_version = "3.15.7.106331";
  DashboardLogic logic(status_, programs_);
  EXPECT_EQ(logic.handle("getUserRole", 0.0), "PROGRAMMER");
  EXPECT_EQ(logic.handle("setUserRole operator", 0.0), "Setting user role: operator");
  EXPECT_EQ(logic.handle("getUserRole", 0.0), "OPERATOR");
  EXPECT_EQ(logic.handle("setUserRole king", 0.0), "Failed setting user role: king");
  EXPECT_EQ(logic.handle("safetystatus", 0.0), "could not understand: 'safetystatus'");
  EXPECT_EQ(logic.handle("is in remote control", 0.0),
            "could not understand: 'is in remote control'");
  EXPECT_EQ(logic.handle("safetymode", 0.0), "Safetymode: NORMAL");
}

TEST_F(DashboardLogicTest, UnknownCommandsAreQuotedBack) {
  DashboardLogic logic(status_, programs_);
  EXPECT_EQ(logic.handle("fly away", 0.0), "could not understand: 'fly away'");
  EXPECT_EQ(logic.handle("playnow", 0.0), "could not understand: 'playnow'");
  EXPECT_EQ(logic.handle("play now", 0.0), "could not understand: 'play now'");
  EXPECT_EQ(logic.handle("", 0.0), "could not understand: ''");
}

}  // namespace
}  // namespace testbed::virtual_peer::ur
