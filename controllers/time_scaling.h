#pragma once
// Quintic (minimum-jerk) time scaling s(t) on [0, T]: s(0)=0, s(T)=1, zero velocity and
// acceleration at both ends, so every move starts and stops smoothly.
#include <algorithm>

namespace testbed::controllers {

struct Scaling {
  double s = 0.0;      // progress, 0..1
  double ds_dt = 0.0;  // 1/s
};

inline Scaling quintic_scaling(double t_s, double duration_s) {
  if (duration_s <= 0.0 || t_s >= duration_s) return {1.0, 0.0};
  if (t_s <= 0.0) return {0.0, 0.0};
  const double u = t_s / duration_s;
  const double u2 = u * u, u3 = u2 * u;
  return {u3 * (10.0 - 15.0 * u + 6.0 * u2), (30.0 * u2 - 60.0 * u3 + 30.0 * u3 * u) / duration_s};
}

// Duration of a quintic move of length L whose peak speed (15/8 L/T) is at most v_max.
inline double quintic_duration_s(double length, double max_speed) {
  return max_speed > 0.0 ? std::max(1e-3, 15.0 / 8.0 * length / max_speed) : 0.0;
}

}  // namespace testbed::controllers
