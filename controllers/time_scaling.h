#pragma once
// Quintic (minimum-jerk) time scaling s(t) on [0, T]: s(0)=0, s(T)=1, zero velocity and
// acceleration at both ends, so every move starts and stops smoothly.
#include <algorithm>
#include <cmath>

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

// Shortest quintic move of `length` within both the speed limit and the acceleration limit
// (the quintic's peak acceleration is 10/sqrt(3) L/T^2); an infinite or zero acceleration limit
// leaves the speed limit alone.
inline double quintic_duration_s(double length, double max_speed, double max_acceleration) {
  const double T = quintic_duration_s(length, max_speed);
  if (!std::isfinite(max_acceleration) || max_acceleration <= 0.0) return T;
  return std::max(T, std::sqrt(10.0 / std::sqrt(3.0) * length / max_acceleration));
}

// A rest-to-rest move of `length` that cruises at max_speed between two minimum-jerk ramps
// (speed 0 -> v as 10u^3 - 15u^4 + 6u^5 over ramp_s = 15/8 v / max_acceleration, whose peak
// acceleration is max_acceleration). Duration length / v + ramp_s: a long pen stroke takes about
// its length over the speed, where one quintic over it would take 15/8 of that. Moves too short
// to reach the speed are one quintic within both limits.
struct CruiseProfile {
  double length = 0.0, speed = 0.0, ramp_s = 0.0, duration_s = 0.0;
  bool cruises = false;  // false: a quintic over duration_s

  CruiseProfile(double length_, double max_speed, double max_acceleration)
      : length(length_), speed(max_speed) {
    ramp_s = 15.0 / 8.0 * max_speed / max_acceleration;
    cruises = length >= max_speed * ramp_s;
    if (cruises) {
      duration_s = length / max_speed + ramp_s;
    } else {
      duration_s = quintic_duration_s(length, max_speed, max_acceleration);
    }
  }

  // Distance travelled (0..length) and its rate at time t.
  void at(double t_s, double& distance, double& speed_now) const {
    if (!cruises) {
      const Scaling sc = quintic_scaling(t_s, duration_s);
      distance = sc.s * length;
      speed_now = sc.ds_dt * length;
      return;
    }
    const auto ramp = [this](double u, double& d, double& v) {  // u in [0, 1] of a ramp
      const double u3 = u * u * u;
      d = speed * ramp_s * (u3 * u * (2.5 - 3.0 * u + u * u));
      v = speed * u3 * (10.0 - 15.0 * u + 6.0 * u * u);
    };
    if (t_s <= 0.0) {
      distance = speed_now = 0.0;
    } else if (t_s >= duration_s) {
      distance = length;
      speed_now = 0.0;
    } else if (t_s < ramp_s) {
      ramp(t_s / ramp_s, distance, speed_now);
    } else if (t_s > duration_s - ramp_s) {
      double d = 0.0;
      ramp((duration_s - t_s) / ramp_s, d, speed_now);
      distance = length - d;
    } else {
      distance = 0.5 * speed * ramp_s + speed * (t_s - ramp_s);
      speed_now = speed;
    }
  }
};

}  // namespace testbed::controllers
