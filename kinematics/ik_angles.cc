#include "kinematics/ik_angles.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace testbed::kinematics {

bool clamp_acos_arg(double& x, bool& singular, double tolerance) {
  singular = std::abs(x) > 1.0 - tolerance;
  if (!(std::abs(x) <= 1.0 + tolerance)) return false;  // also NaN
  x = std::clamp(x, -1.0, 1.0);
  if (singular) x = std::copysign(1.0, x);
  return true;
}

std::optional<double> closest_representation(double theta_rad, double reference_rad, double lo,
                                             double hi) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  std::optional<double> best;
  const double k_lo = std::ceil((lo - theta_rad) / kTwoPi);
  const double k_hi = std::floor((hi - theta_rad) / kTwoPi);
  for (double k = k_lo; k <= k_hi; k += 1.0) {
    const double candidate = theta_rad + kTwoPi * k;
    if (!best || std::abs(candidate - reference_rad) < std::abs(*best - reference_rad)) {
      best = candidate;
    }
  }
  return best;
}

}  // namespace testbed::kinematics
