#include "virtual/ur/output_fields.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace testbed::virtual_peer::ur {

namespace rtde = protocols::rtde;

int register_index(std::string_view name, std::string_view prefix) {
  if (name.substr(0, prefix.size()) != prefix) return -1;
  int index = -1;
  const char* begin = name.data() + prefix.size();
  const auto [ptr, ec] = std::from_chars(begin, name.data() + name.size(), index);
  if (ec != std::errc() || ptr != name.data() + name.size()) return -1;
  return index;
}

namespace {

rtde::Vector6d v6(const Vector6& a) { return {a[0], a[1], a[2], a[3], a[4], a[5]}; }

FieldReader reader_for(const std::string& name, rtde::FieldType type) {
  using S = ControllerSnapshot;
  if (name == "timestamp") return [](const S& s) { return rtde::Value(s.timestamp_s); };
  if (name == "actual_q") return [](const S& s) { return rtde::Value(v6(s.actual_q)); };
  if (name == "actual_qd") return [](const S& s) { return rtde::Value(v6(s.actual_qd)); };
  if (name == "target_q") return [](const S& s) { return rtde::Value(v6(s.target_q)); };
  if (name == "target_qd") return [](const S& s) { return rtde::Value(v6(s.target_qd)); };
  if (name == "actual_TCP_pose") {
    return [](const S& s) { return rtde::Value(v6(s.actual_tcp_pose)); };
  }
  if (name == "target_TCP_pose") {
    return [](const S& s) { return rtde::Value(v6(s.target_tcp_pose)); };
  }
  if (name == "actual_TCP_speed" || name == "target_TCP_speed") {
    return [](const S& s) { return rtde::Value(v6(s.actual_tcp_speed)); };
  }
  if (name == "actual_TCP_force") {
    return [](const S& s) { return rtde::Value(v6(s.actual_tcp_force)); };
  }
  if (name == "tcp_force_scalar") {
    return [](const S& s) {
      const auto& f = s.actual_tcp_force;
      return rtde::Value(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]));
    };
  }
  if (name == "robot_mode") return [](const S& s) { return rtde::Value(s.robot_mode); };
  if (name == "safety_mode" || name == "safety_status") {
    return [](const S& s) { return rtde::Value(s.safety_mode); };
  }
  if (name == "runtime_state") return [](const S& s) { return rtde::Value(s.runtime_state); };
  if (name == "robot_status_bits") {
    return [](const S& s) { return rtde::Value(s.robot_status_bits); };
  }
  if (name == "safety_status_bits") {
    return [](const S& s) { return rtde::Value(s.safety_status_bits); };
  }
  if (name == "speed_scaling") return [](const S& s) { return rtde::Value(s.speed_scaling); };
  if (name == "target_speed_fraction") {
    return [](const S& s) { return rtde::Value(s.target_speed_fraction); };
  }
  if (name == "actual_digital_output_bits") {
    return [](const S& s) { return rtde::Value(std::uint64_t{s.standard_digital_output}); };
  }
  if (name == "joint_mode") {
    // 253 JOINT_RUNNING_MODE when powered and released, 239 JOINT_POWER_OFF_MODE otherwise.
    return [](const S& s) {
      const std::int32_t m = s.robot_mode == 7 ? 253 : 239;
      return rtde::Value(rtde::Vector6i{m, m, m, m, m, m});
    };
  }
  if (name == "tool_temperature") return [](const S&) { return rtde::Value(30.0); };
  if (name == "joint_temperatures") {
    return [](const S&) { return rtde::Value(rtde::Vector6d{30, 30, 30, 30, 30, 30}); };
  }
  if (name == "actual_main_voltage" || name == "actual_robot_voltage") {
    return [](const S& s) { return rtde::Value(s.robot_mode >= 4 ? 48.0 : 0.0); };
  }
  if (name == "actual_robot_current") {
    return [](const S& s) { return rtde::Value(s.robot_mode >= 5 ? 0.6 : 0.0); };
  }
  if (name == "actual_execution_time") return [](const S&) { return rtde::Value(0.15); };
  if (const int i = register_index(name, "output_int_register_"); i >= 0 && i < 48) {
    return [i](const S& s) { return rtde::Value(s.output_int[i]); };
  }
  if (const int i = register_index(name, "output_double_register_"); i >= 0 && i < 48) {
    return [i](const S& s) { return rtde::Value(s.output_double[i]); };
  }
  if (const int i = register_index(name, "input_int_register_"); i >= 0 && i < 48) {
    return [i](const S& s) { return rtde::Value(s.input_int[i]); };
  }
  if (const int i = register_index(name, "input_double_register_"); i >= 0 && i < 48) {
    return [i](const S& s) { return rtde::Value(s.input_double[i]); };
  }
  if (name == "output_bit_registers0_to_31") {
    return [](const S& s) { return rtde::Value(static_cast<std::uint32_t>(s.output_bits)); };
  }
  if (name == "output_bit_registers32_to_63") {
    return [](const S& s) { return rtde::Value(static_cast<std::uint32_t>(s.output_bits >> 32)); };
  }
  if (name == "input_bit_registers0_to_31") {
    return [](const S& s) { return rtde::Value(static_cast<std::uint32_t>(s.input_bits)); };
  }
  if (name == "input_bit_registers32_to_63") {
    return [](const S& s) { return rtde::Value(static_cast<std::uint32_t>(s.input_bits >> 32)); };
  }
  // Everything else the sim does not model: the zero of its type, fixed.
  const rtde::Value zero = rtde::zero_value(type);
  return [zero](const S&) { return zero; };
}

}  // namespace

std::vector<FieldReader> compile_output_recipe(const std::vector<std::string>& names) {
  std::vector<FieldReader> readers;
  readers.reserve(names.size());
  for (const std::string& name : names) {
    const auto type = rtde::output_field_type(name);
    if (!type) throw std::invalid_argument("not an RTDE output: " + name);
    readers.push_back(reader_for(name, *type));
  }
  return readers;
}

}  // namespace testbed::virtual_peer::ur
