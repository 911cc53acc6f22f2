#pragma once
// The URScript program the `ur` backend runs on the robot, and the register protocol it speaks
// over RTDE, shared by the backend (which writes the registers) and the virtual controller
// (which recognises the program by its first line and executes the same protocol natively:
// it has no URScript interpreter).
//
// Registers 24-47 are the half e-Series leaves to RTDE clients (0-23 belong to the fieldbus
// adapters); CB3 has the same registers. Per control cycle the PC writes one input package:
//   input_int_register_24     command (Command below)
//   input_int_register_25     watchdog counter: the PC increments it every package
//   input_double_register_24..29   joint targets (servoj, rad) or speeds (speedj, rad/s)
//   input_double_register_30  servoj time / speedj and stopj acceleration (s, rad/s^2)
//   input_double_register_31  servoj lookahead time (s)
//   input_double_register_32  servoj gain
// and the program answers in
//   output_int_register_24    status (Status below)
//   output_int_register_25    the last watchdog counter it saw
#include <optional>
#include <string>
#include <string_view>

namespace testbed::protocols::urscript {

enum class Command : int {
  idle = 0,
  servoj = 1,
  speedj = 2,
  stopj = 3,
  teach_on = 4,
  teach_off = 5
};
enum class Status : int {
  not_running = 0,
  ready = 1,     // looping on the registers
  teaching = 2,  // teach mode (freedrive) on
  watchdog = 3,  // the PC went quiet: the arm was stopped and the program ended
};

constexpr int kCommandRegister = 24;
constexpr int kWatchdogRegister = 25;
constexpr int kFirstArgumentRegister = 24;  // doubles 24..32
constexpr int kStatusRegister = 24;
constexpr int kWatchdogEchoRegister = 25;

struct ControlProgramOptions {
  double watchdog_s = 0.024;  // no new counter for this long: stopj and end
  double stop_acceleration_rad_s2 = 4.0;
};

// The first line of every program this project sends; the rest of the line carries the
// options, so the virtual controller runs the same watchdog as the script would.
constexpr std::string_view kHeader = "# testbed control program v1";

std::string control_program(const ControlProgramOptions& options);
// The options of a script that is one of ours (its first line is kHeader ...), else nullopt.
std::optional<ControlProgramOptions> parse_control_program(std::string_view script);

}  // namespace testbed::protocols::urscript
