#pragma once
// Direct force control with a parallel PID (thesis eq. 2.20):
//   U(s) = P E(s) + I E(s)/s + D (N s / (s + N)) E(s),   e = F_r - F (N),  u in m/s.
// Units: P in (m/s)/N, I in (m/s)/(N s), D in m/N, N in rad/s (the derivative filter's pole
// sits at s = -N).
//
// Discretisation (forward Euler, as the thesis's Simulink block): with the integral state xi and
// the derivative-filter state xf (a low-pass of e with pole N),
//   d_k      = D N (e_k - xf_k)                       [= D N (z - 1)/(z - 1 + N dt) e]
//   u_k      = sat(P e_k + I xi_k + d_k)
//   xf_{k+1} = xf_k + N dt (e_k - xf_k)               filter pole z = 1 - N dt
//   xi_{k+1} = xi_k + dt e_k                          (+ anti-windup, below)
// Forward Euler keeps the filter stable only for 0 < N dt < 2 (|1 - N dt| < 1). The thesis's
// "N = 106" (which may be a lost exponent, 10^6):
//   * 250 Hz: N dt = 0.42 -> pole 0.58, stable. 50 Hz: N dt = 2.12 -> pole -1.12: the D term
//     oscillates at the Nyquist rate and grows 12 % per sample. N = 1e6 at 50 Hz: pole -19999,
//     divergence within a few samples at any rate the loop can run.
//   * So with kForwardEuler this class clamps N to 1/dt when N dt > 1 (pole at z = 0: the D term
//     becomes the plain backward difference D (e_k - e_{k-1})/dt, the fastest stable filter) and
//     sets State::derivative_filter_clamped. kBackwardEuler (xf_{k+1} = (xf_k + N dt e_{k+1})/
//     (1 + N dt), pole 1/(1 + N dt)) is stable for every N and is offered as an option.
//   * The real-robot preset's N = 1 rad/s with D = 1 is a lag, not a derivative, over the loop's
//     band: above 1 rad/s the D term is an extra gain D N = 1 on e (2.5x P), below it a
//     derivative.
// Anti-windup (AntiWindup):
//   * kClamping (conditional integration): xi is not integrated in a step where the output is
//     saturated and e has the sign that drives it further into the limit.
//   * kBackCalculation: xi_{k+1} = xi_k + dt (e_k + (u_k - v_k) / (I T_t)), v_k the unsaturated
//     output, tracking time T_t = back_calculation_time_s (forward Euler: needs dt < 2 T_t).
// The thesis's presets are in the units of its identified plant (eq. 4.1, input unit not stated);
// on an SI plant with a stiff contact they are far too high-gain (loop gain P Ke): see the tests.
#include "controllers/force/force_types.h"

namespace testbed::controllers::force {

struct PidGains {
  double p = 0.0;      // (m/s)/N
  double i = 0.0;      // (m/s)/(N s)
  double d = 0.0;      // m/N
  double n_rad_s = 0;  // derivative filter pole (rad/s); 0 disables the D term

  // Thesis sec. 3.1.3, tuned in simulation on the identified model (Table 3.1): P 1, I 0.1,
  // D 0.05, N 106.
  static PidGains thesis_simulation() { return {1.0, 0.1, 0.05, 106.0}; }
  // Thesis sec. 3.1.3, retuned by hand on the IRB120 (Tables 4.4-4.5): P 0.4, I 0.15, D 1, N 1.
  static PidGains thesis_real_robot() { return {0.4, 0.15, 1.0, 1.0}; }
};

enum class AntiWindup { kNone, kClamping, kBackCalculation };
enum class FilterDiscretisation { kForwardEuler, kBackwardEuler };

struct PidParams {
  PidGains gains;
  double min_velocity_m_s = -0.05;  // output limits (m/s)
  double max_velocity_m_s = 0.05;
  AntiWindup anti_windup = AntiWindup::kClamping;
  double back_calculation_time_s = 0.1;  // T_t for kBackCalculation
  FilterDiscretisation filter = FilterDiscretisation::kForwardEuler;
};

struct PidState {
  double integral_N_s = 0.0;  // xi = sum dt e
  double filter_N = 0.0;      // xf, the low-passed error
  double error_N = 0.0;       // last e
  double p_term_m_s = 0.0;    // the three terms of the last output (unsaturated)
  double i_term_m_s = 0.0;
  double d_term_m_s = 0.0;
  double velocity_m_s = 0.0;       // last (saturated) output
  double position_m = 0.0;         // integral of the output
  double effective_n_rad_s = 0.0;  // N actually used (after the 1/dt clamp)
  bool derivative_filter_clamped = false;
  bool saturated = false;
  bool initialised = false;  // the first update sets xf = e (no derivative kick at start)
  void reset() { *this = PidState{}; }
};

class Pid {
 public:
  explicit Pid(PidParams params);

  void reset() { state_.reset(); }
  ForceCommand update(const ForceMeasurement& measurement, const ForceReference& reference,
                      double dt_s);

  const PidParams& params() const { return params_; }
  const PidState& state() const { return state_; }

 private:
  PidParams params_;
  PidState state_;
};

}  // namespace testbed::controllers::force
