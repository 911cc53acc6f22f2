#pragma once
// RTDE's field types and the fields UR's "Real-Time Data Exchange (RTDE) Guide" publishes for
// controller versions 3.x (CB3) and 5.x (e-Series): each name with its type, outputs (what the
// controller sends) and inputs (what a client may write). Both ends use this table: the client
// to check a recipe before it connects, the virtual controller to answer a setup as the robot
// does (a type per name, NOT_FOUND for names it does not know).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace testbed::protocols::rtde {

enum class FieldType {
  BOOL,
  UINT8,
  UINT32,
  UINT64,
  INT32,
  DOUBLE,
  VECTOR3D,
  VECTOR6D,
  VECTOR6INT32,
  VECTOR6UINT32
};

std::string_view type_name(FieldType t);
std::optional<FieldType> type_from_name(std::string_view name);
std::size_t type_size(FieldType t);  // bytes on the wire

using Vector3d = std::array<double, 3>;
using Vector6d = std::array<double, 6>;
using Vector6i = std::array<std::int32_t, 6>;
using Vector6u = std::array<std::uint32_t, 6>;
// One field's value; the alternative's index is the FieldType's.
using Value = std::variant<bool, std::uint8_t, std::uint32_t, std::uint64_t, std::int32_t, double,
                           Vector3d, Vector6d, Vector6i, Vector6u>;
FieldType type_of(const Value& v);
// The zero of a type (what a field the virtual controller does not model starts at).
Value zero_value(FieldType t);

// Types of the guide's fields; nullopt for a name the controller does not have.
std::optional<FieldType> output_field_type(std::string_view name);
std::optional<FieldType> input_field_type(std::string_view name);
// Every name, for listings and tests.
const std::vector<std::pair<std::string, FieldType>>& output_fields();
const std::vector<std::pair<std::string, FieldType>>& input_fields();

}  // namespace testbed::protocols::rtde
