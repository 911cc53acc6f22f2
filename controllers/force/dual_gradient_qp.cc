#include "controllers/force/dual_gradient_qp.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace testbed::controllers::force {

DualGradientQp::DualGradientQp(const Eigen::MatrixXd& H, const Eigen::MatrixXd& G)
    : H_(H), G_(G), llt_(H) {
  if (H.rows() != H.cols() || G.cols() != H.rows() || llt_.info() != Eigen::Success) {
    throw std::invalid_argument("DualGradientQp: H must be square positive definite, G m x n");
  }
  Hinv_Gt_ = llt_.solve(G.transpose());
  M_ = G * Hinv_Gt_;
  M_ = 0.5 * (M_ + M_.transpose()).eval();
  if (M_.rows() > 0) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M_, Eigen::EigenvaluesOnly);
    lipschitz_ = std::max(eig.eigenvalues().maxCoeff(), 1e-300);
  }
}

QpResult DualGradientQp::solve(const Eigen::VectorXd& f, const Eigen::VectorXd& h,
                               const Eigen::VectorXd& dual_warm_start,
                               const QpSettings& settings) const {
  const Eigen::Index m = G_.rows();
  QpResult out;
  const Eigen::VectorXd z0 = -llt_.solve(f);
  if (m == 0) {
    out.z = z0;
    out.dual.resize(0);
    out.converged = true;
    out.kkt_residual = (H_ * out.z + f).cwiseAbs().maxCoeff();
    return out;
  }
  const Eigen::VectorXd c = G_ * z0 - h;
  Eigen::VectorXd y = dual_warm_start.size() == m ? dual_warm_start.cwiseMax(0.0).eval()
                                                  : Eigen::VectorXd::Zero(m).eval();
  Eigen::VectorXd y_prev = y;
  Eigen::VectorXd w(m), g(m), s(m), y_new(m);
  const double inv_l = 1.0 / lipschitz_;
  double t = 1.0;

  auto converged = [&](const Eigen::VectorXd& dual, Eigen::VectorXd& slack) {
    slack.noalias() = c - M_ * dual;  // G z(dual) - h
    out.primal_violation = std::max(0.0, slack.maxCoeff());
    const double comp = dual.cwiseProduct(slack).cwiseAbs().maxCoeff();
    return out.primal_violation <= settings.feasibility_tolerance &&
           comp <= settings.complementarity_tolerance;
  };

  bool done = converged(y, s);
  int k = 0;
  while (!done && k < settings.max_iterations) {
    const double t_next = 0.5 * (1.0 + std::sqrt(1.0 + 4.0 * t * t));
    const double beta = (t - 1.0) / t_next;
    w = y + beta * (y - y_prev);
    g.noalias() = c - M_ * w;
    y_new = (w + inv_l * g).cwiseMax(0.0);
    // Adaptive restart: drop the momentum when it points against the gradient.
    if (g.dot(y_new - y) < 0.0) {
      t = 1.0;
    } else {
      t = t_next;
    }
    y_prev = y;
    y = y_new;
    ++k;
    done = converged(y, s);
  }
  out.iterations = k;
  out.converged = done;
  out.dual = y;
  out.z = z0 - Hinv_Gt_ * y;
  if (!done && settings.max_polish_steps > 0) polish(f, h, settings, &out);
  const double comp = y.cwiseProduct(s).cwiseAbs().maxCoeff();
  const double stat = (H_ * out.z + f + G_.transpose() * y).cwiseAbs().maxCoeff();
  out.kkt_residual = std::max({out.primal_violation, comp, stat});
  return out;
}

void DualGradientQp::polish(const Eigen::VectorXd& f, const Eigen::VectorXd& h,
                            const QpSettings& settings, QpResult* out) const {
  const Eigen::Index m = G_.rows(), n = H_.rows();
  std::vector<char> active(m, 0);
  const double y_max = out->dual.size() ? out->dual.maxCoeff() : 0.0;
  for (Eigen::Index i = 0; i < m; ++i) active[i] = out->dual(i) > 1e-6 * y_max;
  for (int step = 0; step < settings.max_polish_steps; ++step) {
    std::vector<Eigen::Index> rows;
    for (Eigen::Index i = 0; i < m; ++i) {
      if (active[i]) rows.push_back(i);
    }
    const Eigen::Index na = static_cast<Eigen::Index>(rows.size());
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + na, n + na);
    Eigen::VectorXd rhs(n + na);
    K.topLeftCorner(n, n) = H_;
    rhs.head(n) = -f;
    for (Eigen::Index a = 0; a < na; ++a) {
      K.block(n + a, 0, 1, n) = G_.row(rows[a]);
      K.block(0, n + a, n, 1) = G_.row(rows[a]).transpose();
      rhs(n + a) = h(rows[a]);
    }
    const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
    const Eigen::VectorXd z = sol.head(n);
    // Drop the most negative multiplier, else add the most violated constraint, else done.
    Eigen::Index worst = -1;
    double worst_val = -settings.complementarity_tolerance;
    for (Eigen::Index a = 0; a < na; ++a) {
      if (sol(n + a) < worst_val) {
        worst_val = sol(n + a);
        worst = rows[a];
      }
    }
    ++out->polish_steps;
    if (worst >= 0) {
      active[worst] = 0;
      continue;
    }
    const Eigen::VectorXd slack = G_ * z - h;
    Eigen::Index viol = -1;
    double viol_val = settings.feasibility_tolerance;
    for (Eigen::Index i = 0; i < m; ++i) {
      if (!active[i] && slack(i) > viol_val) {
        viol_val = slack(i);
        viol = i;
      }
    }
    if (viol >= 0) {
      active[viol] = 1;
      continue;
    }
    Eigen::VectorXd y = Eigen::VectorXd::Zero(m);
    for (Eigen::Index a = 0; a < na; ++a) y(rows[a]) = std::max(0.0, sol(n + a));
    out->z = z;
    out->dual = y;
    out->primal_violation = std::max(0.0, slack.maxCoeff());
    const double comp = y.cwiseProduct(slack).cwiseAbs().maxCoeff();
    const double stat = (H_ * z + f + G_.transpose() * y).cwiseAbs().maxCoeff();
    out->kkt_residual = std::max({out->primal_violation, comp, stat});
    out->converged = true;
    return;
  }
}

}  // namespace testbed::controllers::force
