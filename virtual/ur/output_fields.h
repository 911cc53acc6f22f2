#pragma once
// RTDE output fields from the virtual controller's state: a recipe is compiled once into one
// reader per field. Fields the sim models carry its values; the others are constants a booted,
// idle robot plausibly reports (analog inputs 0 V, tool and joint temperatures 30 C, 48 V
// supply), with the type UR's RTDE guide gives them.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "protocols/rtde/rtde_fields.h"
#include "virtual/ur/controller_snapshot.h"

namespace testbed::virtual_peer::ur {

// The index of a register field "<prefix><n>" (e.g. prefix "input_int_register_"), or -1.
int register_index(std::string_view name, std::string_view prefix);

using FieldReader = std::function<protocols::rtde::Value(const ControllerSnapshot&)>;

// One reader per name (names must be output fields: check with output_field_type first).
std::vector<FieldReader> compile_output_recipe(const std::vector<std::string>& names);

}  // namespace testbed::virtual_peer::ur
