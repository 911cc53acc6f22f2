#pragma once
// Model predictive direct force control (thesis sec. 2.5.1, 3.1.5: prediction horizon 20,
// control horizon 10), condensed formulation with input and input-rate bounds.
//
// Model: a DiscreteModel (A, B, C) augmented with an input disturbance d for offset-free
// tracking (the plant's integrator makes an output disturbance unobservable):
//   xa = [x; d],  Aa = [A B; 0 1],  Ba = [B; 0],  Ca = [C 0]
// estimated by a steady-state Kalman filter (filter form, see lqg.h) with process noise
// diag(qw B B^T + qs I, qd) and measurement noise rv.
// Prediction over Np steps with Nc free moves U = [u_0 .. u_{Nc-1}] (u_j = u_{Nc-1} for j >= Nc):
//   Y = Phi xa + Theta U,  Phi_i = Ca Aa^i,  Theta_{i,min(j,Nc-1)} += Ca Aa^(i-1-j) Ba  (j < i)
// Cost, with r the force reference, u_s the steady-state input for (r, d) (steady_state_target)
// and u_{-1} the previously applied input:
//   J = qy |Y - r|^2 + ru sum (u_j - u_s)^2 + rdu sum (u_j - u_{j-1})^2
//     = 0.5 U^T H U + f^T U + const,
//   H = 2 (qy Theta^T Theta + ru I + rdu D^T D),   D: first-difference matrix,
//   f = 2 (qy Theta^T (Phi xa - r 1) - ru u_s 1 - rdu D^T e_0 u_{-1}).
// Constraints (rows with infinite bounds are dropped):
//   u_min <= u_j <= u_max,   du_min <= u_j - u_{j-1} <= du_max  (du = acceleration bound * dt).
// Solved by DualGradientQp (dual_gradient_qp.h) warm-started with the previous dual. The applied
// move u_0 is finally clipped to [max(u_min, u_{-1} + du_min), min(u_max, u_{-1} + du_max)] so
// every command meets both bounds exactly even at the solver's tolerance or iteration cap.
// Solve statistics (iterations, KKT residual) are in the state; the caller times update().
#include <Eigen/Core>

#include "controllers/force/discrete_model.h"
#include "controllers/force/dual_gradient_qp.h"
#include "controllers/force/force_types.h"

namespace testbed::controllers::force {

struct MpcParams {
  int prediction_horizon = 20;     // Np (thesis: 20)
  int control_horizon = 10;        // Nc (thesis: 10)
  double output_weight = 1.0;      // qy (1/N^2)
  double input_weight = 1.0;       // ru ((s/m)^2), on u - u_s
  double input_rate_weight = 1e4;  // rdu ((s/m)^2), on u_j - u_{j-1}
  double min_velocity_m_s = -0.05;
  double max_velocity_m_s = 0.05;
  double max_acceleration_m_s2 = 1.0;  // |u_j - u_{j-1}| <= max_acceleration_m_s2 dt
  double process_noise = 1e-6;         // qw ((m/s)^2, through B)
  double disturbance_noise = 1e-8;     // qd ((m/s)^2 per step, random walk of d)
  double state_noise = 1e-12;          // qs
  double measurement_noise_N2 = 0.01;  // rv
  QpSettings qp;
};

struct MpcState {
  Eigen::VectorXd x_prior;     // [x; d]_{k|k-1}
  Eigen::VectorXd x_filtered;  // [x; d]_{k|k}
  Eigen::VectorXd dual;        // last QP dual (warm start)
  Eigen::VectorXd plan_m_s;    // last U
  double velocity_m_s = 0.0;   // last applied u (u_{-1} of the next step)
  double position_m = 0.0;
  double target_input_m_s = 0.0;  // u_s
  int qp_iterations = 0;          // gradient iterations
  int qp_polish_steps = 0;        // active-set polish steps
  double kkt_residual = 0.0;
  double clip_m_s = 0.0;  // |applied - u_0 from the QP|
  bool converged = true;
  bool saturated = false;  // some bound is active on u_0
  void reset() {
    x_prior.setZero();
    x_filtered.setZero();
    dual.setZero();
    plan_m_s.setZero();
    velocity_m_s = position_m = target_input_m_s = kkt_residual = clip_m_s = 0.0;
    qp_iterations = qp_polish_steps = 0;
    converged = true;
    saturated = false;
  }
};

class Mpc {
 public:
  Mpc(DiscreteModel model, MpcParams params);

  void reset() { state_.reset(); }
  ForceCommand update(const ForceMeasurement& measurement, const ForceReference& reference,
                      double dt_s);

  const MpcParams& params() const { return params_; }
  const MpcState& state() const { return state_; }
  const DiscreteModel& model() const { return model_; }
  // The condensed prediction Y = phi() xa + theta() U and the QP Hessian, for tests.
  const Eigen::MatrixXd& phi() const { return phi_; }
  const Eigen::MatrixXd& theta() const { return theta_; }
  const Eigen::MatrixXd& hessian() const { return H_; }
  const Eigen::VectorXd& kalman_gain() const { return kalman_gain_; }

 private:
  DiscreteModel model_;
  MpcParams params_;
  MpcState state_;
  Eigen::MatrixXd Aa_;
  Eigen::VectorXd Ba_;
  Eigen::RowVectorXd Ca_;
  Eigen::VectorXd kalman_gain_;
  Eigen::MatrixXd phi_, theta_, H_, G_;
  Eigen::VectorXd theta_t_ones_;  // qy Theta^T 1
  Eigen::MatrixXd theta_t_phi_;   // qy Theta^T Phi
  // Constraint rows: kind 0 u <= max, 1 -u <= -min, 2 du <= dmax, 3 -du <= -dmin, at move j.
  Eigen::VectorXi row_kind_, row_move_;
  double u_s_per_r_ = 0.0, u_s_per_d_ = 0.0;
  DualGradientQp qp_;
};

}  // namespace testbed::controllers::force
