// libFuzzer target: --set overrides. The input is split at newlines into overrides applied to
// the demo-like scenario; a Scenario or a ScenarioError must come out.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> overrides;
  std::stringstream in(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(in, line);) overrides.push_back(line);
  try {
    testbed::scenario::parse_scenario(
        "name: fuzz\ncontrol: {rate_hz: 125}\ntask: {square: {side_m: 0.05}}\n", "fuzz.yaml",
        overrides);
  } catch (const testbed::scenario::ScenarioError&) {
  }
  return 0;
}
