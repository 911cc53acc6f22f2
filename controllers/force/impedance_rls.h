#pragma once
// Adaptive impedance force control (thesis sec. 2.5.2, 2.6.3, 3.1.1-3.1.2, eqs. 3.1-3.6).
//
// Contact model and RLS (eq. 3.1), x = penetration (positive = pressing), F compressive:
//   F = Ke (x - xe) + De xdot = phi^T theta,  phi = [x, xdot, 1]^T,  theta = [Ke, De, c]^T
// where c = -Ke xe (the thesis writes the third parameter as "Ke xe"; its sign just follows the
// regressor's constant 1). Recursive least squares with forgetting factor lambda in (0, 1]:
//   eps_k   = F_k - phi_k^T theta_{k-1}
//   g_k     = P_{k-1} phi_k / (lambda + phi_k^T P_{k-1} phi_k)
//   theta_k = theta_{k-1} + g_k eps_k
//   P_k     = (P_{k-1} - g_k phi_k^T P_{k-1}) / lambda          (lambda = 1: eq. 3.1 exactly)
// P is re-symmetrised every step. Covariance reset: P <- diag(initial_covariance) when
// trace(P) exceeds max_covariance_trace (windup of P under poor excitation with lambda < 1), and on
// demand with reset_covariance(). RLS runs only while F > min_contact_force_N (the model holds in
// contact only). The regressor uses the measured x, xdot when ForceMeasurement::has_motion,
// otherwise the controller's own references (the thesis's ideal velocity-servo assumption).
//
// Control law. Thesis eq. 3.2 is xddot = (F - F_r - D xdot)/M with its force sign opposite to
// ours (its eq. 3.4 has DC gain -1 from F_r to F). With the convention of force_types.h (F > 0
// compressive, x > 0 pressing) the same law reads
//   xddot_r = (F_r - F - D xdot_r) / M                                      (3.2')
// and, with an ideal velocity servo and F = Ke x + De xdot,
//   F(s)/F_r(s) = (De s + Ke) / (M s^2 + (D + De) s + Ke)                   (3.4', DC gain 1)
// Matching s^2 + 2 zeta w s + w^2 (eq. 3.5) gives eq. 3.6 unchanged:
//   M = Ke / w^2,   D = 2 zeta Ke / w - De    (Ke, De: the current RLS estimates, clamped to
//   [min_stiffness, max_stiffness] and >= 0; D is clamped to >= 0).
// The closed loop then does not depend on Ke: the same w gives the same step on any surface.
// Discretisation (forward Euler), per update with a_k from the current references:
//   a_k = (F_r - F_k - D v_k)/M,   x_{k+1} = x_k + dt v_k,   v_{k+1} = sat(v_k + dt a_k)
// and the command is v_{k+1} (clipped to the velocity limits; the clip also stops the integrator).
#include <Eigen/Core>

#include "controllers/force/force_types.h"

namespace testbed::controllers::force {

struct ImpedanceRlsParams {
  double omega_rad_s = 10.0;  // w: the closed-loop double pole at -w for zeta = 1 (thesis: 5)
  double zeta = 1.0;          // damping ratio (thesis: 1, no overshoot)
  double forgetting_factor = 0.999;  // lambda
  // [Ke N/m, De N s/m, c N]. Start Ke at the stiffest surface expected: an overestimate only
  // slows the first transient (M too large), an underestimate raises the loop gain by the ratio.
  Eigen::Vector3d initial_theta{5000.0, 10.0, 0.0};
  Eigen::Vector3d initial_covariance{1e8, 1e5, 1e2};  // diag of P_0 (per noise variance)
  double max_covariance_trace = 1e10;                 // reset P to P_0 above this
  double min_contact_force_N = 0.2;                   // RLS only above this force
  double min_stiffness_N_m = 50.0;                    // clamp of Ke used by the pole placement
  double max_stiffness_N_m = 1e6;
  double min_velocity_m_s = -0.05;
  double max_velocity_m_s = 0.05;
};

struct ImpedanceRlsState {
  Eigen::Vector3d theta = Eigen::Vector3d::Zero();       // [Ke, De, c]
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // P
  double prediction_error_N = 0.0;                       // eps of the last RLS step
  double mass_kg = 0.0;                                  // M of the last step
  double damping_N_s_m = 0.0;                            // D of the last step
  double acceleration_m_s2 = 0.0;
  double velocity_m_s = 0.0;  // v_r, the command
  double position_m = 0.0;    // x_r
  long rls_updates = 0;
  long covariance_resets = 0;
  bool saturated = false;
  void reset() { *this = ImpedanceRlsState{}; }
};

class ImpedanceRls {
 public:
  explicit ImpedanceRls(ImpedanceRlsParams params);

  void reset();             // references to 0, theta and P to their initial values
  void reset_covariance();  // P <- P_0, theta kept
  ForceCommand update(const ForceMeasurement& measurement, const ForceReference& reference,
                      double dt_s);

  double stiffness_estimate_N_m() const { return state_.theta(0); }
  double damping_estimate_N_s_m() const { return state_.theta(1); }
  double offset_estimate_N() const { return state_.theta(2); }  // c = -Ke xe
  const ImpedanceRlsParams& params() const { return params_; }
  const ImpedanceRlsState& state() const { return state_; }

 private:
  ImpedanceRlsParams params_;
  ImpedanceRlsState state_;
};

}  // namespace testbed::controllers::force
