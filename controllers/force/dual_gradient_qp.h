#pragma once
// A small dense QP solver for MPC:
//   min_z 0.5 z^T H z + f^T z   s.t.   G z <= h          (H > 0, n and m small: ~10 and ~40)
// solved through its dual, which is a box-constrained (y >= 0) concave QP:
//   z(y) = -H^-1 (f + G^T y),   grad = G z(y) - h = c - M y,   c = G z0 - h,  M = G H^-1 G^T
// with projected gradient ascent accelerated by Nesterov/FISTA momentum and gradient-based
// adaptive restart (O'Donoghue & Candes 2015), step 1/L, L = lambda_max(M); this is GPAD
// (Patrinos & Bemporad 2014). Why this and not a primal method: with input AND input-rate bounds
// the primal feasible set is a polytope, not a box, while the dual set is always the box y >= 0,
// so the projection is a clamp; M, H^-1 and L depend only on the horizon and the weights and
// are factored once, and each iteration is one m x m mat-vec (~1600 flops), with no allocation.
// Warm start: the caller passes the previous (shifted) dual. Ceres is not used: it is a
// nonlinear least-squares solver with only simple parameter bounds and far more overhead than a
// 10-variable QP warrants.
// Termination, on the current dual iterate (stationarity is exact by construction):
//   max(G z - h)_+ <= feasibility_tolerance  and  max |y_i (G z - h)_i| <= complementarity_tol.
// kkt_residual = max(primal violation, complementarity, |H z + f + G^T y|_inf).
// Ill-conditioned problems (stiff contact, light rate weight) make the dual gradient slow, so if
// it has not met the tolerances after max_iterations, a primal-dual active-set polish takes its
// active set (y_i > 0) and solves the equality-constrained KKT system exactly, dropping the most
// negative multiplier or adding the most violated constraint per step (max_polish_steps), which
// ends on the exact solution in a few steps for these sizes.
// Dual methods are only approximately primal-feasible at the tolerance: callers that need exact
// feasibility (Mpc) clip the applied move to its bounds afterwards.
#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace testbed::controllers::force {

struct QpSettings {
  int max_iterations = 200;
  int max_polish_steps = 200;  // active-set steps after the gradient phase, if it did not converge
  double feasibility_tolerance = 1e-9;
  double complementarity_tolerance = 1e-9;
};

struct QpResult {
  Eigen::VectorXd z;
  Eigen::VectorXd dual;
  int iterations = 0;    // gradient iterations
  int polish_steps = 0;  // active-set steps (0 when the gradient phase converged)
  double kkt_residual = 0.0;
  double primal_violation = 0.0;
  bool converged = false;
};

class DualGradientQp {
 public:
  DualGradientQp() = default;
  DualGradientQp(const Eigen::MatrixXd& H, const Eigen::MatrixXd& G);

  // dual_warm_start: size m (negative entries are clamped to 0), or empty for y = 0.
  QpResult solve(const Eigen::VectorXd& f, const Eigen::VectorXd& h,
                 const Eigen::VectorXd& dual_warm_start, const QpSettings& settings) const;

  int variables() const { return static_cast<int>(H_.rows()); }
  int constraints() const { return static_cast<int>(G_.rows()); }
  double lipschitz() const { return lipschitz_; }

 private:
  void polish(const Eigen::VectorXd& f, const Eigen::VectorXd& h, const QpSettings& settings,
              QpResult* out) const;
  Eigen::MatrixXd H_, G_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd Hinv_Gt_;  // H^-1 G^T (n x m)
  Eigen::MatrixXd M_;        // G H^-1 G^T (m x m)
  double lipschitz_ = 1.0;
};

}  // namespace testbed::controllers::force
