#pragma once
// The scenario schema as JSON Schema (draft 2020-12), from the same visit() lists the reader and
// the writer walk: every key with its type, unit (from the key's suffix), default and allowed
// values. `testbed schema` prints it; scenarios/scenario.schema.json is a copy for editors (YAML
// language servers), kept equal to the binary's output by a test.
#include <string>

namespace testbed::scenario {

std::string scenario_json_schema();

// The unit a key's name gives (`rate_hz` -> "Hz", `stiffness_N_m` -> "N/m"); empty when none.
std::string unit_of_key(const std::string& key);

}  // namespace testbed::scenario
