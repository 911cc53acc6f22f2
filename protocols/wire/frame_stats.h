#pragma once
// What a stream parser saw: good frames, bad ones (counted and skipped, never turned into
// values), the bad frames since the last good one and why the last one was bad. A backend turns
// `bad_in_row` past its limit into a device fault.
#include <cstdint>

namespace testbed::protocols::wire {

struct FrameStats {
  std::int64_t good = 0;
  std::int64_t bad = 0;
  int bad_in_row = 0;
  const char* last_error = "";  // a static string: "checksum", "not a number", ...

  void count_good() {
    ++good;
    bad_in_row = 0;
  }
  void count_bad(const char* why) {
    ++bad;
    ++bad_in_row;
    last_error = why;
  }
};

}  // namespace testbed::protocols::wire
