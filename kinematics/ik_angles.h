#pragma once
// Angle helpers shared by the closed-form IK solvers (UR5, IRB120).
#include <optional>

namespace testbed::kinematics {

// Snaps an acos argument onto [-1, 1]. Returns false if it lies beyond 1 + tolerance (no real
// angle; NaN too); sets `singular` when it was within the tolerance of +-1 (the two branches of
// the acos merge there).
bool clamp_acos_arg(double& x, bool& singular, double tolerance);

// The representation theta + 2 pi k inside [lo, hi] closest to the reference; nullopt if none.
std::optional<double> closest_representation(double theta_rad, double reference_rad, double lo,
                                             double hi);

}  // namespace testbed::kinematics
