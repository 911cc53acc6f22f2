#include "protocols/primary/robot_state.h"

#include <string>

#include "protocols/wire/byte_io.h"

namespace testbed::protocols::primary {
namespace {

using wire::ByteReader;
using wire::ByteWriter;

// Data bytes after the sub-package header (see robot_state.h for the layouts).
constexpr std::size_t kRobotModeDataSize = 8 + 7 + 2 + 3 * 8 + 1;
constexpr std::size_t kJointDataSize = 6 * (3 * 8 + 4 * 4 + 1);
constexpr std::size_t kCartesianInfoSize = 12 * 8;

// Writes size + type, then `write_data`, then fills the size in.
template <typename WriteData>
void sub_package(ByteWriter& writer, RobotStateSubType type, WriteData write_data) {
  const std::size_t start = writer.size();
  writer.put(std::int32_t{0});
  writer.put(static_cast<std::uint8_t>(type));
  write_data();
  writer.patch(start, static_cast<std::int32_t>(writer.size() - start));
}

void write_robot_mode_data(ByteWriter& w, const RobotModeData& d) {
  w.put<std::uint64_t>(d.timestamp);
  for (const bool flag : {d.is_real_robot_connected, d.is_real_robot_enabled, d.is_robot_power_on,
                          d.is_emergency_stopped, d.is_protective_stopped, d.is_program_running,
                          d.is_program_paused}) {
    w.put<std::uint8_t>(flag ? 1 : 0);
  }
  w.put<std::uint8_t>(d.robot_mode);
  w.put<std::uint8_t>(d.control_mode);
  w.put<double>(d.target_speed_fraction);
  w.put<double>(d.speed_scaling);
  w.put<double>(d.target_speed_fraction_limit);
  w.put<std::uint8_t>(d.reserved);
}

// A flag byte: any value but 0 is true (a byte read as bool would be undefined past 0 and 1).
bool boolean(ByteReader& r) { return r.get<std::uint8_t>() != 0; }

RobotModeData read_robot_mode_data(ByteReader& r) {
  RobotModeData d;
  d.timestamp = r.get<std::uint64_t>();
  d.is_real_robot_connected = boolean(r);
  d.is_real_robot_enabled = boolean(r);
  d.is_robot_power_on = boolean(r);
  d.is_emergency_stopped = boolean(r);
  d.is_protective_stopped = boolean(r);
  d.is_program_running = boolean(r);
  d.is_program_paused = boolean(r);
  d.robot_mode = r.get<std::uint8_t>();
  d.control_mode = r.get<std::uint8_t>();
  d.target_speed_fraction = r.get<double>();
  d.speed_scaling = r.get<double>();
  d.target_speed_fraction_limit = r.get<double>();
  d.reserved = r.get<std::uint8_t>();
  return d;
}

void write_joint_data(ByteWriter& w, const JointData& d) {
  for (const JointState& j : d.joints) {
    w.put<double>(j.q_actual);
    w.put<double>(j.q_target);
    w.put<double>(j.qd_actual);
    w.put<float>(j.current_actual);
    w.put<float>(j.voltage_actual);
    w.put<float>(j.motor_temperature);
    w.put<float>(j.micro_temperature);
    w.put<std::uint8_t>(j.joint_mode);
  }
}

JointData read_joint_data(ByteReader& r) {
  JointData d;
  for (JointState& j : d.joints) {
    j.q_actual = r.get<double>();
    j.q_target = r.get<double>();
    j.qd_actual = r.get<double>();
    j.current_actual = r.get<float>();
    j.voltage_actual = r.get<float>();
    j.motor_temperature = r.get<float>();
    j.micro_temperature = r.get<float>();
    j.joint_mode = r.get<std::uint8_t>();
  }
  return d;
}

void write_cartesian_info(ByteWriter& w, const CartesianInfo& d) {
  for (const double v : d.flange_pose) w.put<double>(v);
  for (const double v : d.tcp_offset) w.put<double>(v);
}

CartesianInfo read_cartesian_info(ByteReader& r) {
  CartesianInfo d;
  for (double& v : d.flange_pose) v = r.get<double>();
  for (double& v : d.tcp_offset) v = r.get<double>();
  return d;
}

std::string too_short(const char* what, std::size_t got, std::size_t needed) {
  return std::string(what) + " has " + std::to_string(got) + " data bytes, the layout needs " +
         std::to_string(needed);
}

}  // namespace

std::vector<std::uint8_t> encode_robot_state(const RobotState& state) {
  std::vector<std::uint8_t> payload;
  ByteWriter writer(payload);
  if (state.robot_mode) {
    sub_package(writer, RobotStateSubType::robot_mode_data,
                [&] { write_robot_mode_data(writer, *state.robot_mode); });
  }
  if (state.joint_data) {
    sub_package(writer, RobotStateSubType::joint_data,
                [&] { write_joint_data(writer, *state.joint_data); });
  }
  if (state.cartesian_info) {
    sub_package(writer, RobotStateSubType::cartesian_info,
                [&] { write_cartesian_info(writer, *state.cartesian_info); });
  }
  return encode_package(PackageType::robot_state, payload);
}

Decoded<RobotState> decode_robot_state(std::span<const std::uint8_t> payload) {
  using Result = Decoded<RobotState>;
  RobotState state;
  std::span<const std::uint8_t> rest = payload;
  while (!rest.empty()) {
    // A sub-package has the same size + type header as a package.
    const Decoded<Package> sub = decode_package(rest);
    if (!sub) return Result::fail("robot state sub-package: " + sub.error);
    // Each layout's size is checked before it is read: the reader (which throws past its end)
    // never throws here.
    ByteReader reader(sub.value->payload);
    const std::size_t data_size = sub.value->payload.size();
    switch (static_cast<RobotStateSubType>(sub.value->type)) {
      case RobotStateSubType::robot_mode_data:
        if (data_size < kRobotModeDataSize) {
          return Result::fail(too_short("robot mode data", data_size, kRobotModeDataSize));
        }
        state.robot_mode = read_robot_mode_data(reader);
        break;
      case RobotStateSubType::joint_data:
        if (data_size < kJointDataSize) {
          return Result::fail(too_short("joint data", data_size, kJointDataSize));
        }
        state.joint_data = read_joint_data(reader);
        break;
      case RobotStateSubType::cartesian_info:
        if (data_size < kCartesianInfoSize) {
          return Result::fail(too_short("cartesian info", data_size, kCartesianInfoSize));
        }
        state.cartesian_info = read_cartesian_info(reader);
        break;
      default:
        state.skipped_sub_types.push_back(sub.value->type);
        break;
    }
    rest = rest.subspan(sub.value->size);
  }
  return Result::ok(std::move(state));
}

}  // namespace testbed::protocols::primary
