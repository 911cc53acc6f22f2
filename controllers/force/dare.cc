#include "controllers/force/dare.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <stdexcept>

namespace testbed::controllers::force {

namespace {

Eigen::MatrixXd riccati_step(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                             const Eigen::MatrixXd& X) {
  const Eigen::MatrixXd BtX = B.transpose() * X;
  const Eigen::MatrixXd S = R + BtX * B;
  const Eigen::MatrixXd Xn =
      A.transpose() * X * A - (BtX * A).transpose() * S.partialPivLu().solve(BtX * A) + Q;
  return 0.5 * (Xn + Xn.transpose());
}

}  // namespace

double dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& X) {
  return (riccati_step(A, B, Q, R, X) - X).cwiseAbs().maxCoeff();
}

DareResult solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                      const Eigen::MatrixXd& R, int max_iterations, double tolerance) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != B.cols() ||
      R.cols() != B.cols()) {
    throw std::invalid_argument("solve_dare: dimension mismatch");
  }
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd Ak = A;
  Eigen::MatrixXd Gk = B * R.llt().solve(B.transpose());
  Eigen::MatrixXd Hk = Q;
  DareResult out;
  for (int k = 0; k < max_iterations; ++k) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + Gk * Hk);
    const Eigen::MatrixXd WiA = W.solve(Ak);
    const Eigen::MatrixXd WiG = W.solve(Gk);
    const Eigen::MatrixXd Hn = Hk + Ak.transpose() * Hk * WiA;
    Gk = Gk + Ak * WiG * Ak.transpose();
    Ak = Ak * WiA;
    const double change = (Hn - Hk).cwiseAbs().maxCoeff();
    Hk = 0.5 * (Hn + Hn.transpose());
    Gk = 0.5 * (Gk + Gk.transpose()).eval();
    out.iterations = k + 1;
    if (change <= tolerance * std::max(1.0, Hk.cwiseAbs().maxCoeff())) {
      out.converged = true;
      break;
    }
  }
  for (int k = 0; k < 2; ++k) Hk = riccati_step(A, B, Q, R, Hk);
  out.X = Hk;
  const Eigen::MatrixXd BtX = B.transpose() * Hk;
  out.K = (R + BtX * B).partialPivLu().solve(BtX * A);
  out.residual = dare_residual(A, B, Q, R, Hk);
  out.relative_residual = out.residual / std::max(1.0, Hk.cwiseAbs().maxCoeff());
  return out;
}

}  // namespace testbed::controllers::force
