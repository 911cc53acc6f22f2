#pragma once
// EGM runs the loop: its sample period is the control period, which must be a whole multiple
// of the controller's motion cycle. The one place that turns the period into EGM's milliseconds
// (the registry's check, the connection's RAPID variable).
#include <cmath>
#include <optional>

#include "protocols/egm/testbed_rapid.h"

namespace testbed::hal::abb {

// The sample period in whole milliseconds (4, 8, 12 ...), or nothing when the control period
// is not one EGM can run at.
inline std::optional<long> egm_sample_ms(double control_period_s) {
  const double sample_ms = control_period_s * 1e3;
  const long whole_ms = std::lround(sample_ms);
  if (std::abs(sample_ms - static_cast<double>(whole_ms)) > 1e-6 || whole_ms <= 0 ||
      whole_ms % protocols::egm::kMotionCycleMs != 0) {
    return std::nullopt;
  }
  return whole_ms;
}

}  // namespace testbed::hal::abb
