#pragma once
// ARMAX estimation, A(q) y(t) = B(q) u(t - nk) + C(q) e(t), by the prediction-error method:
// minimise sum eps(t)^2 over theta = [a; b; c], eps = (A y - B u(t-nk)) / C the one-step
// prediction errors. eps is nonlinear in c, so Ceres (Levenberg-Marquardt) solves it with an
// analytic Jacobian (the regressors filtered by 1/C).
//
// Start: Hannan-Rissanen two-stage estimate. A high-order ARX fit approximates the innovations
// e(t); a linear least-squares fit of y on lagged y, u and those innovations gives A, B, C.
// C must stay minimum phase (1/C is the predictor filter): the start is made stable by
// reflecting roots, and a trial step whose C has a root at or beyond max_c_root_modulus is
// rejected (the cost reports failure, Ceres shrinks the step).
// nc = 0 is ARX, whose prediction-error minimum is the least-squares solution: ArxEstimator.
#include "sysid/io_data.h"
#include "sysid/polynomial_model.h"

namespace testbed::sysid {

struct ArmaxEstimatorOptions {
  int max_iterations = 100;
  // Order of the first-stage ARX that estimates the innovations; 0 picks
  // max(20, 2 * (na + nb + nc)).
  int high_order_arx = 0;
  double max_c_root_modulus = 0.995;
  double function_tolerance = 1e-12;
  double parameter_tolerance = 1e-12;
  double gradient_tolerance = 1e-14;
};

struct ArmaxFitReport {
  int iterations = 0;
  bool converged = false;
  double initial_loss = 0.0;  // mean squared prediction error at the two-stage start
  double final_loss = 0.0;
};

class ArmaxEstimator {
 public:
  explicit ArmaxEstimator(ModelOrders orders, ArmaxEstimatorOptions options = {});

  // The prediction-error model; its noise_variance() is the mean squared prediction error.
  PolynomialModel fit(const IoData& data, ArmaxFitReport* report = nullptr) const;

  // The Hannan-Rissanen start alone (C already stabilised).
  PolynomialModel initial_estimate(const IoData& data) const;

  const ModelOrders& orders() const { return orders_; }

 private:
  ModelOrders orders_;
  ArmaxEstimatorOptions options_;
};

}  // namespace testbed::sysid
