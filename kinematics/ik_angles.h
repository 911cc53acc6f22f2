#pragma once
// Angle helpers shared by the closed-form IK solvers (UR5, IRB120).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace testbed::kinematics {

// Snaps an acos argument onto [-1, 1]. Returns false if it lies beyond 1 + tolerance (no real
// angle; NaN too); sets `singular` when it was within the tolerance of +-1 (the two branches of
// the acos merge there).
bool clamp_acos_arg(double& x, bool& singular, double tolerance);

// The representation theta + 2 pi k inside [lo, hi] closest to the reference; nullopt if none.
// Inline: the IK solvers call it for every joint of every branch (48 times per solve).
inline std::optional<double> closest_representation(double theta_rad, double reference_rad,
                                                    double lo, double hi) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  constexpr double kTurnsPerRad = 1.0 / kTwoPi;  // a multiply, not a division per joint
  // |theta + 2 pi k - reference| is convex in k with its minimum at the rounded k0: if that
  // candidate is inside the limits it is the answer (the usual case) ...
  // Round to nearest by the 1.5 * 2^52 shift (exact for |x| < 2^51): floor and nearbyint are
  // library calls or long sequences without SSE4.1, and this runs 34-48 times per solve.
  constexpr double kRoundShift = 6755399441055744.0;
  const double k0 = ((reference_rad - theta_rad) * kTurnsPerRad + kRoundShift) - kRoundShift;
  const double nearest = theta_rad + kTwoPi * k0;
  if (nearest >= lo && nearest <= hi) return nearest;
  // ... else k0 clamped to the in-limit range of k is.
  const double k_lo = std::ceil((lo - theta_rad) * kTurnsPerRad);
  const double k_hi = std::floor((hi - theta_rad) * kTurnsPerRad);
  if (!(k_lo <= k_hi)) return std::nullopt;  // no turn fits (NaN too)
  return theta_rad + kTwoPi * std::clamp(k0, k_lo, k_hi);
}

// theta + pi or theta - pi, whichever stays in (-pi, pi]: atan2(-y, -x) from atan2(y, x).
inline double turned_by_pi(double theta_rad) {
  return theta_rad > 0.0 ? theta_rad - std::numbers::pi : theta_rad + std::numbers::pi;
}

}  // namespace testbed::kinematics
