#pragma once
// Discrete algebraic Riccati equation
//   X = A^T X A - A^T X B (R + B^T X B)^-1 B^T X A + Q,   Q = Q^T >= 0, R = R^T > 0
// solved by the structured doubling algorithm (SDA; Chu, Fan, Lin 2005), with G = B R^-1 B^T:
//   W_k = I + G_k H_k
//   A_{k+1} = A_k W_k^-1 A_k,  G_{k+1} = G_k + A_k W_k^-1 G_k A_k^T,
//   H_{k+1} = H_k + A_k^T H_k W_k^-1 A_k,   H_k -> X.
// Why: one doubling step equals 2^k steps of the plain Riccati recursion X <- A^T X A - .. + Q
// (which converges only linearly, at rate |closed-loop pole|^2 per step: thousands of steps for
// the slow poles of an integrating force loop with integral action), it converges
// quadratically, needs only LU solves (no Schur/QZ, which Eigen lacks in generalised form), and
// handles the unit-circle eigenvalues of A (integrators) as long as (A, B) is stabilisable and
// (A, Q) detectable. Two plain Riccati steps then polish X, and the residual of the equation
// itself is returned so the caller can check it (not just the step size).
#include <Eigen/Core>

namespace testbed::controllers::force {

struct DareResult {
  Eigen::MatrixXd X;
  Eigen::MatrixXd K;             // (R + B^T X B)^-1 B^T X A: the LQR gain, u = -K x
  int iterations = 0;            // doubling steps
  double residual = 0.0;         // max-abs of the DARE residual
  double relative_residual = 0;  // residual / max(1, max-abs X)
  bool converged = false;
};

DareResult solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                      const Eigen::MatrixXd& R, int max_iterations = 60, double tolerance = 1e-13);

// The DARE residual of a candidate X (max-abs entry).
double dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& X);

}  // namespace testbed::controllers::force
