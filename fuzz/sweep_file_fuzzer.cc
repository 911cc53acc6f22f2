// libFuzzer target: sweep-file YAML text in, a plan of runs or a ScenarioError out. Anything
// else (a crash, another exception, a sanitizer report, an allocation past the run bound) is a
// bug. The base scenario named in the text is looked up on disk, so most inputs stop there;
// the seeds name a base that exists (fuzz/corpus/sweep_file/base.yaml, relative to the
// working folder the fuzzers run in: the repository root).
#include <cstddef>
#include <cstdint>
#include <string>

#include "scenario/scenario_error.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_plan.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const testbed::sweep::SweepFile sweep =
        testbed::sweep::parse_sweep_text(text, "fuzz/corpus/sweep_file/fuzz.yaml");
    testbed::sweep::expand_plan(sweep);
  } catch (const testbed::scenario::ScenarioError&) {
    // The expected way to reject input.
  }
  return 0;
}
