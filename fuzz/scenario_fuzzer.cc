// libFuzzer target: scenario YAML text in, a Scenario or a ScenarioError out. Anything else (a
// crash, another exception, a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scenario/loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    testbed::scenario::parse_scenario(text, "fuzz.yaml");
  } catch (const testbed::scenario::ScenarioError&) {
    // The expected way to reject input.
  }
  return 0;
}
