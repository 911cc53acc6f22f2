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
  // |theta + 2 pi k - reference| is convex in k with its minimum at the rounded k0, so the
  // closest in-limit representation is k0 clamped to the in-limit k range: the same candidates
  // theta + 2 pi k as a scan over that range, without the scan.
  const double k_lo = std::ceil((lo - theta_rad) / kTwoPi);
  const double k_hi = std::floor((hi - theta_rad) / kTwoPi);
  if (!(k_lo <= k_hi)) return std::nullopt;  // no turn fits (NaN too)
  const double k0 = std::nearbyint((reference_rad - theta_rad) / kTwoPi);
  return theta_rad + kTwoPi * std::clamp(k0, k_lo, k_hi);
}

}  // namespace testbed::kinematics
