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

}  // namespace testbed::kinematics
