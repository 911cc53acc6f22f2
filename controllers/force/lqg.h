#pragma once
// LQG direct force control: LQR with integral action + a steady-state Kalman filter, designed on
// a DiscreteModel (thesis sec. 2.5.1 eqs. 2.21-2.22, 3.1.4; Matlab's lqg(.., QI) equivalent).
//
// Design (design_lqg), model x_{k+1} = A x + B u, y = C x, sample time dt:
//   integral of the error   q_{k+1} = q_k + dt (r_k - y_k)
//   augmented              [x; q]_{k+1} = [A 0; -dt C 1] [x; q] + [B; 0] u
//   LQR cost               sum qy y^2 + qi q^2 + ru u^2  ->  Q = diag(qy C^T C, qi), R = ru
//                          DARE (dare.h) -> u = -[Lx Li] [x; q]
//   Kalman (filter form)   process noise W = qw B B^T + qs I (qw: input-referred, (m/s)^2),
//                          measurement noise V = rv (N^2): the dual DARE on (A^T, C^T) gives the
//                          prior covariance P and the gain Kf = P C^T / (C P C^T + V).
//   reference feed-forward (x_s, u_s) = steady_state_target(model, r)   (linear in r)
// Per update (dt within a factor of two of model.dt_s: one step of the model per sample):
//   xf = x_{k|k-1} + Kf (y_k - C x_{k|k-1})                   measurement update
//   u  = sat(u_s - Lx (xf - x_s) - Li q_k)
//   q_{k+1} = q_k + dt (r - y_k)   unless saturated and the error pushes further (clamping)
//   x_{k+1|k} = A xf + B u                                     time update with the applied u
#include <Eigen/Core>

#include "controllers/force/dare.h"
#include "controllers/force/discrete_model.h"
#include "controllers/force/force_types.h"

namespace testbed::controllers::force {

struct LqgWeights {
  double output_weight = 1.0;          // qy (1/N^2)
  double integral_weight = 10.0;       // qi (1/(N s)^2)
  double input_weight = 1e4;           // ru ((s/m)^2)
  double process_noise = 1e-6;         // qw ((m/s)^2, through B)
  double state_noise = 1e-12;          // qs (regularisation on every state)
  double measurement_noise_N2 = 0.01;  // rv (N^2)
};

struct LqgLimits {
  double min_velocity_m_s = -0.05;
  double max_velocity_m_s = 0.05;
};

struct LqgDesign {
  DiscreteModel model;
  Eigen::RowVectorXd state_gain;   // Lx
  double integral_gain = 0.0;      // Li
  Eigen::VectorXd kalman_gain;     // Kf (filter form)
  Eigen::VectorXd target_x_per_N;  // x_s for r = 1 N
  double target_u_per_N = 0.0;     // u_s for r = 1 N
  DareResult lqr;                  // the control DARE (residual, iterations)
  DareResult kalman;               // the estimation DARE
};

struct LqgState {
  Eigen::VectorXd x_prior;  // x_{k|k-1}
  Eigen::VectorXd x_filtered;
  double integral_N_s = 0.0;
  double innovation_N = 0.0;
  double velocity_m_s = 0.0;
  double position_m = 0.0;
  bool saturated = false;
  void reset() {
    x_prior.setZero();
    x_filtered.setZero();
    integral_N_s = innovation_N = velocity_m_s = position_m = 0.0;
    saturated = false;
  }
};

class Lqg {
 public:
  Lqg(LqgDesign design, LqgLimits limits);

  void reset() { state_.reset(); }
  ForceCommand update(const ForceMeasurement& measurement, const ForceReference& reference,
                      double dt_s);

  const LqgDesign& design() const { return design_; }
  const LqgLimits& limits() const { return limits_; }
  const LqgState& state() const { return state_; }

 private:
  LqgDesign design_;
  LqgLimits limits_;
  LqgState state_;
};

// Throws std::invalid_argument on bad weights; the DAREs' residuals are in the design.
Lqg design_lqg(const DiscreteModel& model, const LqgWeights& weights, const LqgLimits& limits = {});

// Steady-state Kalman gain (filter form) and the prior-covariance DARE for x+ = A x + w,
// y = C x + v, cov(w) = W, var(v) = V.
struct KalmanDesign {
  Eigen::VectorXd gain;
  DareResult dare;
};
KalmanDesign design_kalman(const Eigen::MatrixXd& A, const Eigen::RowVectorXd& C,
                           const Eigen::MatrixXd& W, double V);

}  // namespace testbed::controllers::force
