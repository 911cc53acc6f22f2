#pragma once
// The robot state message (package type 16, sent at 10 Hz): sub-packages, each int32
// packageSize (itself included) + uint8 packageType + data. Source: UR "Client Interface"
// document (ClientInterfaces_Primary) for CB3 3.x and e-Series 5.x (5.9 edition). For these
// three sub-packages CB3 3.5+ and e-Series 5.x have the same layout (the version table of the
// ROS-Industrial ur_modern_driver agrees: CB3 added the last byte of robot mode data in 3.5),
// so neither encoder nor decoder takes the generation:
//   robot mode data (0): uint64 timestamp; bool isRealRobotConnected, isRealRobotEnabled,
//     isRobotPowerOn, isEmergencyStopped, isProtectiveStopped, isProgramRunning,
//     isProgramPaused; uint8 robotMode, controlMode; double targetSpeedFraction, speedScaling,
//     targetSpeedFractionLimit; uint8 reserved ("internal use"). 47 bytes. CB3 3.2-3.4 sent
//     46 (no reserved byte): rejected here, as the layout is 3.5+.
//   joint data (1): for each of 6 joints: double q_actual, q_target, qd_actual; float I_actual,
//     V_actual, T_motor, T_micro (deprecated); uint8 jointMode. 251 bytes on both.
//   cartesian info (4): double X, Y, Z, Rx, Ry, Rz (flange pose in base), then the TCP offset
//     as 6 doubles. 101 bytes on both.
// Other sub-packages (tool data 2, masterboard 3, kinematics 5, configuration 6, ...) are
// skipped by their size, as the document asks clients to do; the document also says newer
// software may append fields, so a sub-package longer than its layout is read and the rest
// ignored. One shorter than its layout, or whose size runs past the package, is an error.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "protocols/primary/package.h"

namespace testbed::protocols::primary {

enum class RobotStateSubType : std::uint8_t {
  robot_mode_data = 0,
  joint_data = 1,
  cartesian_info = 4,
};

struct RobotModeData {
  std::uint64_t timestamp = 0;  // controller clock, microseconds
  bool is_real_robot_connected = true;
  bool is_real_robot_enabled = true;
  bool is_robot_power_on = false;
  bool is_emergency_stopped = false;
  bool is_protective_stopped = false;
  bool is_program_running = false;
  bool is_program_paused = false;
  std::uint8_t robot_mode = 3;    // RTDE robot_mode numbers (3 POWER_OFF, 7 RUNNING, ...)
  std::uint8_t control_mode = 0;  // 0 position, 1 teach, 2 force, 3 torque
  double target_speed_fraction = 1.0;
  double speed_scaling = 1.0;
  double target_speed_fraction_limit = 1.0;
  std::uint8_t reserved = 0;
};

struct JointState {
  double q_actual = 0;
  double q_target = 0;
  double qd_actual = 0;
  float current_actual = 0;  // I_actual, A
  float voltage_actual = 0;  // V_actual, V
  float motor_temperature = 0;
  float micro_temperature = 0;    // T_micro, deprecated by UR
  std::uint8_t joint_mode = 253;  // 253 running
};

struct JointData {
  std::array<JointState, 6> joints{};
};

struct CartesianInfo {
  std::array<double, 6> flange_pose{};  // X, Y, Z (m), Rx, Ry, Rz (rotation vector, rad)
  std::array<double, 6> tcp_offset{};
};

struct RobotState {
  std::optional<RobotModeData> robot_mode;
  std::optional<JointData> joint_data;
  std::optional<CartesianInfo> cartesian_info;
  std::vector<std::uint8_t> skipped_sub_types;  // decode only: sub-packages not read, in order
};

// The whole type-16 package with the sub-packages that are set, in type order.
std::vector<std::uint8_t> encode_robot_state(const RobotState& state);

// `payload`: a type-16 package's payload (decode_package's).
Decoded<RobotState> decode_robot_state(std::span<const std::uint8_t> payload);

}  // namespace testbed::protocols::primary
