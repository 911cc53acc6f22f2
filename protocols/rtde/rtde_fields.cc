#include "protocols/rtde/rtde_fields.h"

#include <fmt/format.h>
#include <algorithm>

namespace testbed::protocols::rtde {

namespace {

constexpr std::array<std::string_view, 10> kTypeNames = {
    "BOOL",   "UINT8",    "UINT32",   "UINT64",       "INT32",
    "DOUBLE", "VECTOR3D", "VECTOR6D", "VECTOR6INT32", "VECTOR6UINT32"};

using FieldList = std::vector<std::pair<std::string, FieldType>>;

// The general-purpose registers: 48 int and 48 double per direction (0-23 are the fieldbus
// half on e-Series, 24-47 the half for RTDE clients), the bit registers as two 32-bit words
// and 64 single bits (64-127).
void add_registers(FieldList& f, std::string_view direction) {
  for (int i = 0; i < 48; ++i) {
    f.emplace_back(fmt::format("{}_int_register_{}", direction, i), FieldType::INT32);
    f.emplace_back(fmt::format("{}_double_register_{}", direction, i), FieldType::DOUBLE);
  }
  f.emplace_back(fmt::format("{}_bit_registers0_to_31", direction), FieldType::UINT32);
  f.emplace_back(fmt::format("{}_bit_registers32_to_63", direction), FieldType::UINT32);
  for (int i = 64; i < 128; ++i) {
    f.emplace_back(fmt::format("{}_bit_register_{}", direction, i), FieldType::BOOL);
  }
}

FieldList make_outputs() {
  using T = FieldType;
  FieldList f = {
      {"timestamp", T::DOUBLE},
      {"target_q", T::VECTOR6D},
      {"target_qd", T::VECTOR6D},
      {"target_qdd", T::VECTOR6D},
      {"target_current", T::VECTOR6D},
      {"target_moment", T::VECTOR6D},
      {"actual_q", T::VECTOR6D},
      {"actual_qd", T::VECTOR6D},
      {"actual_current", T::VECTOR6D},
      {"actual_current_window", T::VECTOR6D},
      {"joint_control_output", T::VECTOR6D},
      {"actual_TCP_pose", T::VECTOR6D},
      {"actual_TCP_speed", T::VECTOR6D},
      {"actual_TCP_force", T::VECTOR6D},
      {"target_TCP_pose", T::VECTOR6D},
      {"target_TCP_speed", T::VECTOR6D},
      {"actual_digital_input_bits", T::UINT64},
      {"joint_temperatures", T::VECTOR6D},
      {"actual_execution_time", T::DOUBLE},
      {"robot_mode", T::INT32},
      {"joint_mode", T::VECTOR6INT32},
      {"safety_mode", T::INT32},
      {"safety_status", T::INT32},
      {"actual_tool_accelerometer", T::VECTOR3D},
      {"speed_scaling", T::DOUBLE},
      {"target_speed_fraction", T::DOUBLE},
      {"actual_momentum", T::DOUBLE},
      {"actual_main_voltage", T::DOUBLE},
      {"actual_robot_voltage", T::DOUBLE},
      {"actual_robot_current", T::DOUBLE},
      {"actual_joint_voltage", T::VECTOR6D},
      {"actual_digital_output_bits", T::UINT64},
      {"runtime_state", T::UINT32},
      {"elbow_position", T::VECTOR3D},
      {"elbow_velocity", T::VECTOR3D},
      {"robot_status_bits", T::UINT32},
      {"safety_status_bits", T::UINT32},
      {"analog_io_types", T::UINT32},
      {"standard_analog_input0", T::DOUBLE},
      {"standard_analog_input1", T::DOUBLE},
      {"standard_analog_output0", T::DOUBLE},
      {"standard_analog_output1", T::DOUBLE},
      {"io_current", T::DOUBLE},
      {"euromap67_input_bits", T::UINT32},
      {"euromap67_output_bits", T::UINT32},
      {"euromap67_24V_voltage", T::DOUBLE},
      {"euromap67_24V_current", T::DOUBLE},
      {"tool_mode", T::UINT32},
      {"tool_analog_input_types", T::UINT32},
      {"tool_analog_input0", T::DOUBLE},
      {"tool_analog_input1", T::DOUBLE},
      {"tool_output_voltage", T::INT32},
      {"tool_output_current", T::DOUBLE},
      {"tool_temperature", T::DOUBLE},
      {"tcp_force_scalar", T::DOUBLE},
      {"tool_output_mode", T::UINT8},
      {"tool_digital_output0_mode", T::UINT8},
      {"tool_digital_output1_mode", T::UINT8},
      {"payload", T::DOUBLE},
      {"payload_cog", T::VECTOR3D},
      {"payload_inertia", T::VECTOR6D},
      {"script_control_line", T::UINT32},
      {"ft_raw_wrench", T::VECTOR6D},
      {"joint_position_deviation_ratio", T::DOUBLE},
      {"collision_detection_ratio", T::DOUBLE},
      {"time_scale_source", T::INT32},
      {"tcp_offset", T::VECTOR6D},
  };
  add_registers(f, "output");
  // The controller also reports its input registers back as outputs.
  add_registers(f, "input");
  return f;
}

FieldList make_inputs() {
  using T = FieldType;
  FieldList f = {
      {"speed_slider_mask", T::UINT32},
      {"speed_slider_fraction", T::DOUBLE},
      {"standard_digital_output_mask", T::UINT8},
      {"standard_digital_output", T::UINT8},
      {"configurable_digital_output_mask", T::UINT8},
      {"configurable_digital_output", T::UINT8},
      {"tool_digital_output_mask", T::UINT8},
      {"tool_digital_output", T::UINT8},
      {"standard_analog_output_mask", T::UINT8},
      {"standard_analog_output_type", T::UINT8},
      {"standard_analog_output_0", T::DOUBLE},
      {"standard_analog_output_1", T::DOUBLE},
      {"external_force_torque", T::VECTOR6D},
  };
  add_registers(f, "input");
  return f;
}

std::optional<FieldType> find(const FieldList& list, std::string_view name) {
  const auto it = std::find_if(list.begin(), list.end(),
                               [&](const auto& entry) { return entry.first == name; });
  if (it == list.end()) return std::nullopt;
  return it->second;
}

}  // namespace

std::string_view type_name(FieldType t) { return kTypeNames[static_cast<std::size_t>(t)]; }

std::optional<FieldType> type_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kTypeNames.size(); ++i) {
    if (kTypeNames[i] == name) return static_cast<FieldType>(i);
  }
  return std::nullopt;
}

std::size_t type_size(FieldType t) {
  switch (t) {
    case FieldType::BOOL:
    case FieldType::UINT8:
      return 1;
    case FieldType::UINT32:
    case FieldType::INT32:
      return 4;
    case FieldType::UINT64:
    case FieldType::DOUBLE:
      return 8;
    case FieldType::VECTOR3D:
      return 24;
    case FieldType::VECTOR6D:
      return 48;
    case FieldType::VECTOR6INT32:
    case FieldType::VECTOR6UINT32:
      return 24;
  }
  return 0;
}

FieldType type_of(const Value& v) { return static_cast<FieldType>(v.index()); }

Value zero_value(FieldType t) {
  switch (t) {
    case FieldType::BOOL:
      return false;
    case FieldType::UINT8:
      return std::uint8_t{0};
    case FieldType::UINT32:
      return std::uint32_t{0};
    case FieldType::UINT64:
      return std::uint64_t{0};
    case FieldType::INT32:
      return std::int32_t{0};
    case FieldType::DOUBLE:
      return 0.0;
    case FieldType::VECTOR3D:
      return Vector3d{};
    case FieldType::VECTOR6D:
      return Vector6d{};
    case FieldType::VECTOR6INT32:
      return Vector6i{};
    case FieldType::VECTOR6UINT32:
      return Vector6u{};
  }
  return false;
}

const std::vector<std::pair<std::string, FieldType>>& output_fields() {
  static const FieldList list = make_outputs();
  return list;
}

const std::vector<std::pair<std::string, FieldType>>& input_fields() {
  static const FieldList list = make_inputs();
  return list;
}

std::optional<FieldType> output_field_type(std::string_view name) {
  return find(output_fields(), name);
}

std::optional<FieldType> input_field_type(std::string_view name) {
  return find(input_fields(), name);
}

}  // namespace testbed::protocols::rtde
