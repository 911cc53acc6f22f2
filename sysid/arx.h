#pragma once
// ARX estimation, A(q) y(t) = B(q) u(t - nk) + e(t), by linear least squares.
//
// The equation error is linear in theta = [a; b], so the prediction-error estimate is the
// least-squares solution of Phi theta = Y with rows phi(t) = [-y(t-1)..-y(t-na),
// u(t-nk)..u(t-nk-nb+1)], t >= startup_samples(). It is solved by column-pivoting Householder QR
// on Phi itself rather than the normal equations, whose condition number is the square of
// Phi's: the force-loop model has a pole at z ~ 1, so the lagged outputs are nearly collinear.
// Simulation and k-step prediction of the result are on PolynomialModel (shared with ARMAX).
#include <Eigen/Core>

#include "sysid/io_data.h"
#include "sysid/polynomial_model.h"

namespace testbed::sysid {

class ArxEstimator {
 public:
  // orders.nc must be 0.
  explicit ArxEstimator(ModelOrders orders);

  // The least-squares model; its noise_variance() is the mean squared equation error.
  PolynomialModel fit(const IoData& data) const;

  // Regression matrix and target vector for the orders (rows t = startup_samples()..N-1).
  void build_regression(const IoData& data, Eigen::MatrixXd& phi, Eigen::VectorXd& target) const;

  const ModelOrders& orders() const { return orders_; }

 private:
  ModelOrders orders_;
};

}  // namespace testbed::sysid
