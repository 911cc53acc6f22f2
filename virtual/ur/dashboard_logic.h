#pragma once
// The state and replies behind the virtual UR's dashboard server (TCP 29999): one command line
// in, the reply line out, exactly as UR's "Dashboard Server e-Series, port 29999" and
// "Dashboard Server CB-Series, port 29999" articles give them. Pure: the server loop owns the
// socket and passes the time in, so a session can be replayed in a test.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "protocols/dashboard/modes.h"

namespace testbed::virtual_peer::ur {

namespace dashboard = protocols::dashboard;

// Shared with the rest of the virtual controller (RTDE, primary), which reads and writes it
// under its own mutex.
struct UrControllerStatus {
  dashboard::RobotMode robot_mode = dashboard::RobotMode::POWER_OFF;
  dashboard::SafetyStatus safety_status = dashboard::SafetyStatus::NORMAL;
  bool remote_control = true;  // e-Series pendant in Remote (else Local) control
  std::string loaded_program;  // "" none, else as the robot shows it: "/programs/<file>.urp"
  dashboard::ProgramState program_state = dashboard::ProgramState::STOPPED;
  bool e_series = true;  // else CB3 (reply strings and the command set differ)
  std::string polyscope_version = "5.11.1.108318";
  std::string polyscope_build_date = "Nov 19 2021";
  double speed_slider_fraction = 1.0;
  std::string loaded_installation = "/programs/default.installation";
  std::string operational_mode = "NONE";  // e-Series: NONE (no mode password), MANUAL, AUTOMATIC
  std::string user_role = "PROGRAMMER";   // CB3 only
  std::string popup_text;                 // "" no popup shown
  bool program_saved = true;
  std::string robot_model = "UR5";
  std::string serial_number = "20185500001";  // UR serials start with the year
  std::vector<std::string> log_messages;      // from addToLog
  double protective_stop_time_s = 0.0;        // when the last protective stop happened
};

// One per client connection (as the robot's server keeps per-connection state: quit, and
// whether the connection was opened in Remote control). Every method reads or writes the
// shared status: call them under the controller's status mutex.
class DashboardLogic {
 public:
  // Programs and installations are looked up below `programs_dir`, which stands for the
  // robot's /programs folder.
  DashboardLogic(UrControllerStatus& status, std::filesystem::path programs_dir);

  // One command line (without the newline) -> the reply line (without the newline).
  std::string handle(std::string_view line, double now_s);
  // Applies the timed transitions that are due (power on: BOOTING then IDLE; brake release:
  // RUNNING). Call often; handle() calls it first.
  void advance(double now_s);
  // After "quit" ("Disconnected") the server closes this connection.
  bool quit_requested() const { return quit_requested_; }

  // Fault injection by the controller, each a consistent state change.
  void protective_stop(double now_s);  // program paused; unlock 5 s later at the earliest
  void emergency_stop();               // robot e-stop: power off, program stopped
  void release_emergency_stop();       // safety NORMAL again; the robot stays powered off
  void power_off();

  // UR refuses "unlock protective stop" for this long after the stop.
  static constexpr double kProtectiveStopUnlockDelay_s = 5.0;
  // Virtual timings: power on reaches IDLE, brake release reaches RUNNING, after these.
  static constexpr double kBootTime_s = 0.5;
  static constexpr double kBrakeReleaseTime_s = 0.5;

 private:
  struct Command;  // one entry of the command table (dashboard_logic.cc)
  static const std::vector<Command>& commands();

  std::string load_program(std::string_view file, double now_s);
  std::string load_installation(std::string_view file, double now_s);
  std::string play(std::string_view, double now_s);
  std::string stop(std::string_view, double now_s);
  std::string pause(std::string_view, double now_s);
  std::string quit(std::string_view, double now_s);
  std::string shutdown(std::string_view, double now_s);
  std::string running(std::string_view, double now_s);
  std::string robotmode(std::string_view, double now_s);
  std::string get_loaded_program(std::string_view, double now_s);
  std::string popup(std::string_view text, double now_s);
  std::string close_popup(std::string_view, double now_s);
  std::string add_to_log(std::string_view message, double now_s);
  std::string is_program_saved(std::string_view, double now_s);
  std::string program_state(std::string_view, double now_s);
  std::string polyscope_version(std::string_view, double now_s);
  std::string version(std::string_view, double now_s);
  std::string set_operational_mode(std::string_view mode, double now_s);
  std::string get_operational_mode(std::string_view, double now_s);
  std::string clear_operational_mode(std::string_view, double now_s);
  std::string power_on(std::string_view, double now_s);
  std::string power_off_command(std::string_view, double now_s);
  std::string brake_release(std::string_view, double now_s);
  std::string safetystatus(std::string_view, double now_s);
  std::string safetymode(std::string_view, double now_s);
  std::string unlock_protective_stop(std::string_view, double now_s);
  std::string close_safety_popup(std::string_view, double now_s);
  std::string restart_safety(std::string_view, double now_s);
  std::string get_robot_model(std::string_view, double now_s);
  std::string get_serial_number(std::string_view, double now_s);
  std::string is_in_remote_control(std::string_view, double now_s);
  std::string generate_flight_report(std::string_view report_type, double now_s);
  std::string generate_support_file(std::string_view folder, double now_s);
  std::string save_log(std::string_view, double now_s);
  std::string get_user_role(std::string_view, double now_s);
  std::string set_user_role(std::string_view role, double now_s);

  // The robot-side path ("/programs/x.urp") of an existing file below programs_dir, or "".
  std::string find_robot_file(std::string_view file) const;
  std::string loaded_program_name() const;
  void schedule_mode(double at_s, dashboard::RobotMode mode);
  bool remote_control_allowed() const;

  struct ScheduledMode {
    double at_s;
    dashboard::RobotMode mode;
  };

  UrControllerStatus& status_;
  std::filesystem::path programs_dir_;
  std::vector<ScheduledMode> schedule_;  // ordered by time
  bool remote_at_connect_;
  bool quit_requested_ = false;
};

}  // namespace testbed::virtual_peer::ur
