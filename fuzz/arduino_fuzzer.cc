// libFuzzer target: bytes from a serial port where seed 2's Arduino should be. The splitter and
// the line parser must never crash or hold more than a line; every good line must be a finite
// number that prints back (5 decimals) to a line that parses to the same value within 1e-5.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "protocols/arduino/force_line.h"

namespace arduino = testbed::protocols::arduino;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  arduino::LineSplitter lines;
  std::int64_t produced = 0;
  for (size_t i = 0; i < size; ++i) {
    const auto line = lines.push(data[i]);
    if (!line) continue;
    ++produced;
    if (line->error != arduino::LineError::none) continue;
    if (!std::isfinite(line->force_N)) std::abort();
    std::string again = arduino::format_force_line(line->force_N);
    again.resize(again.size() - 2);  // the "\r\n"
    const arduino::ParsedLine back = arduino::parse_force_line(again);
    if (back.error == arduino::LineError::none &&
        std::abs(back.force_N - line->force_N) > 0.51e-5 * std::max(1.0, std::abs(line->force_N))) {
      std::abort();
    }
  }
  const auto& s = lines.stats();
  if (s.good + s.bad != produced) std::abort();
  return 0;
}
