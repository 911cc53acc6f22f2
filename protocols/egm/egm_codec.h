#pragma once
// EGM datagrams <-> plain structs in SI units, for both ends: hal/abb (the PC: decodes EgmRobot,
// encodes EgmSensor) and virtual/abb (the robot: the other way round), and the fuzzer. No
// sockets, no clocks. The protobuf types (egm.proto) stay inside the codec.
//
// Units: the structs are in radians, rad/s, metres and seconds; the wire is in degrees, deg/s
// and millimetres (egm.proto). Limits, so a datagram from the network cannot take a parser or a
// servo anywhere unexpected: at most kMaxDatagramBytes (EGM's messages are a few hundred bytes;
// the UDP payload of one Ethernet frame is 1472), exactly 6 robot joints, finite numbers, the
// parts a message must have (header with the right type, joints) present. Anything else throws
// EgmError naming what is wrong.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace testbed::protocols::egm {

using Bytes = std::vector<std::uint8_t>;
using ByteSpan = std::span<const std::uint8_t>;
using Joints = std::array<double, 6>;

constexpr std::size_t kMaxDatagramBytes = 1400;
constexpr int kRobotJoints = 6;

class EgmError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class MessageType {
  undefined = 0,
  command = 1,
  data = 2,
  correction = 3,
  path_correction = 4
};
enum class MotorState { undefined = 0, on = 1, off = 2 };
enum class MciState { undefined = 0, error = 1, stopped = 2, running = 3 };
enum class RapidState { undefined = 0, stopped = 1, running = 2 };
const char* to_string(MotorState s);
const char* to_string(MciState s);
const char* to_string(RapidState s);

// EgmRobot: the controller's state, one per sample period.
struct RobotMessage {
  std::uint32_t seqno = 0;
  std::uint32_t tm_ms = 0;
  Joints q_rad{};                                       // feedBack.joints (required)
  std::optional<double> feedback_time_s;                // feedBack.time (s since 1970)
  std::optional<Joints> planned_q_rad;                  // planned.joints
  std::optional<std::array<double, 3>> tcp_position_m;  // feedBack.cartesian.pos
  std::optional<std::array<double, 4>> tcp_quaternion;  // u0 (w), u1, u2, u3
  MotorState motor_state = MotorState::undefined;
  MciState mci_state = MciState::undefined;
  RapidState rapid_state = RapidState::undefined;
  bool convergence_met = false;
  // measuredForce: Fx Fy Fz (N), Tx Ty Tz (N m) of the force control sensor; force_active is
  // its fcActive (false also when the robot sends no measuredForce at all).
  bool force_active = false;
  std::optional<std::array<double, 6>> force;
  std::optional<double> utilization_percent;
};

// EgmSensor: the PC's answer, joint targets and (optionally) joint speed references.
struct SensorMessage {
  std::uint32_t seqno = 0;
  std::uint32_t tm_ms = 0;
  Joints q_rad{};                  // planned.joints
  std::optional<Joints> qd_rad_s;  // speedRef.joints
};

// Throw EgmError on anything the limits above refuse.
Bytes encode(const RobotMessage& m);
RobotMessage decode_robot(ByteSpan datagram);
Bytes encode(const SensorMessage& m);
SensorMessage decode_sensor(ByteSpan datagram);

}  // namespace testbed::protocols::egm
