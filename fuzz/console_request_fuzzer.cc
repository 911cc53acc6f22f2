// libFuzzer target: the console's wire input. The bytes are POST /api/run's body, checked
// against a fingerprint program's operator parameters (a 400/404/422 or overrides must come
// out), and the same bytes fed to the run-folder CSV tailer in two pieces.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "console/csv_tail.h"
#include "console/run_request.h"

namespace {

std::vector<testbed::console::ScenarioInfo>* g_catalog = nullptr;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const auto dir = std::filesystem::temp_directory_path() / "console_request_fuzzer";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "fp.yaml")
      << "name: fp\ncell: irb120_fingerprint\ntask:\n  type: fingerprint_program\n"
         "  fingerprint:\n    force_N: 5\n    program:\n      - for_each_sensor:\n"
         "          - repeat: {times: 2, steps: [approach, {press: {until: capture}}, "
         "release]}\n";
  g_catalog = new std::vector<testbed::console::ScenarioInfo>(testbed::console::load_catalog(dir));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto result = testbed::console::parse_start_request(text, *g_catalog);
  if (const auto* e = std::get_if<testbed::console::RequestError>(&result)) {
    if (e->http_status < 400 || e->http_status > 499) __builtin_trap();
  }
  testbed::console::CsvTail tail("/nonexistent");
  tail.feed(text.substr(0, size / 2));
  tail.feed(text.substr(size / 2));
  return 0;
}
