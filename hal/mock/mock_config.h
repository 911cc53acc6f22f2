#pragma once
// The mock backends' sections, `devices.<device>.mock` and `devices.<device>.mock_rt`.
#include <vector>

#include "scenario/checks.h"

namespace testbed::hal::mock {

namespace checks = scenario::checks;

// Backend `mock`: the device steps on demand with the loop (no physics; a sensor reads force_N).
struct MockConfig {
  static constexpr const char* kName = "mock";
  std::vector<double> force_N = {0.0, 0.0, 0.0};  // what a mock force sensor reads
  template <class V>
  void visit(V& v) {
    v.field("force_N", force_N, checks::size_is(3));
  }
};

// Backend `mock_rt`: the device streams on its own thread at its own rate, as a networked
// controller or sensor does, and paces the loop in real time (the arm); faults on purpose.
struct MockRtConfig {
  static constexpr const char* kName = "mock_rt";
  double rate_hz = 0.0;  // 0: the control rate
  std::vector<double> force_N = {0.0, 0.0, 0.0};
  int drop_every_n = 0;         // every n-th packet is never sent (0: none)
  int delay_every_n = 0;        // every n-th packet is late (0: none) ...
  double delay_s = 0.0;         // ... by this much
  double silent_after_s = 0.0;  // the device goes quiet after this time (0: never)
  template <class V>
  void visit(V& v) {
    v.field("rate_hz", rate_hz, checks::in_range(0.0, 10000.0));
    v.field("force_N", force_N, checks::size_is(3));
    v.field("drop_every_n", drop_every_n, checks::at_least(0));
    v.field("delay_every_n", delay_every_n, checks::at_least(0));
    v.field("delay_s", delay_s, checks::in_range(0.0, 10.0));
    v.field("silent_after_s", silent_after_s, checks::in_range(0.0, 86400.0));
  }
};

}  // namespace testbed::hal::mock
