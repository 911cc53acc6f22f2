#include "controllers/force/mpc.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>

#include "tests/force_control/force_sim.h"

namespace testbed::controllers::force {
namespace {

using test::ContactPlant;

double step5(double) { return 5.0; }

MpcParams si_params() {
  MpcParams p;
  p.output_weight = 1.0;
  p.input_weight = 1e3;
  p.input_rate_weight = 3e4;
  p.min_velocity_m_s = -0.05;
  p.max_velocity_m_s = 0.05;
  p.max_acceleration_m_s2 = 1.0;
  p.process_noise = 1e-4;
  p.disturbance_noise = 1e-8;
  return p;
}

DiscreteModel nominal_model(double rate) {
  return make_contact_servo_model(test::kSeriesStiffness_N_m, 10.0, 0.02, 1, 1.0 / rate);
}

TEST(Mpc, StepOnSeriesContact) {
  const test::PublishedStep want[2] = {{0.104, 3.75, 0.300}, {0.071, 1.91, 0.124}};
  int i = 0;
  for (double rate : {50.0, 250.0}) {
    Mpc mpc(nominal_model(rate), si_params());
    ContactPlant plant({}, 1.0 / rate);
    const test::Trace tr = test::simulate(mpc, plant, step5, 4.0, 1.0 / rate);
    const analysis::StepMetrics m = test::step_metrics(tr, 0.0, 5.0);
    test::print_metrics("MPC Np 20 Nc 10, Ke 1818, " + std::to_string(int(rate)) + " Hz", m);
    EXPECT_TRUE(test::settled(m, 1.5));
    test::expect_step_metrics(m, want[i++], 1.0 / rate, std::to_string(int(rate)) + " Hz");
  }
}

TEST(Mpc, RespectsInputAndRateBoundsEveryStep) {
  for (double rate : {50.0, 250.0}) {
    MpcParams p = si_params();
    p.max_velocity_m_s = 0.004;
    p.min_velocity_m_s = -0.003;
    p.max_acceleration_m_s2 = 0.05;
    p.input_rate_weight = 1e2;  // aggressive, so the bounds are active
    p.input_weight = 1.0;
    Mpc mpc(nominal_model(rate), p);
    ContactPlant plant({}, 1.0 / rate);
    // Up and down steps so both signs of both bounds are hit.
    const auto ref = [](double t) { return t < 1.5 ? 8.0 : (t < 3.0 ? 1.0 : 5.0); };
    const test::Trace tr = test::simulate(mpc, plant, ref, 5.0, 1.0 / rate);
    const double du = p.max_acceleration_m_s2 / rate;
    int at_u = 0, at_du = 0, max_iter = 0, max_polish = 0, not_conv = 0;
    double prev = 0.0, max_kkt = 0.0;
    for (std::size_t k = 0; k < tr.command_m_s.size(); ++k) {
      const double u = tr.command_m_s[k];
      EXPECT_LE(u, p.max_velocity_m_s + 1e-15);
      EXPECT_GE(u, p.min_velocity_m_s - 1e-15);
      EXPECT_LE(std::abs(u - prev), du + 1e-15);
      if (u >= p.max_velocity_m_s - 1e-12 || u <= p.min_velocity_m_s + 1e-12) ++at_u;
      if (std::abs(std::abs(u - prev) - du) < 1e-12) ++at_du;
      prev = u;
    }
    // Re-run to collect solver statistics per step.
    Mpc mpc2(nominal_model(rate), p);
    ContactPlant plant2({}, 1.0 / rate);
    for (std::size_t k = 0; k < tr.command_m_s.size(); ++k) {
      const ForceCommand c = mpc2.update(plant2.measure(), {ref(k / rate)}, 1.0 / rate);
      max_iter = std::max(max_iter, mpc2.state().qp_iterations);
      max_polish = std::max(max_polish, mpc2.state().qp_polish_steps);
      max_kkt = std::max(max_kkt, mpc2.state().kkt_residual);
      if (!mpc2.state().converged) ++not_conv;
      plant2.apply(c.velocity_m_s);
    }
    std::printf(
        "[metrics] MPC bounds %g Hz: %zu steps, %d at |u| bound, %d at rate bound, "
        "max QP iterations %d + polish %d, max KKT residual %.2e, not converged %d\n",
        rate, tr.command_m_s.size(), at_u, at_du, max_iter, max_polish, max_kkt, not_conv);
    // Known weakness: with both bounds active the QP is not always solved to tolerance (the
    // dual gradient is slow and the active-set polish can cycle); the applied move is still
    // clipped to the exact bounds above. Guard that it stays the exception.
    EXPECT_LT(not_conv, static_cast<int>(tr.command_m_s.size()) / 10);
    EXPECT_GT(at_u, 0);
    EXPECT_GT(at_du, 0);
  }
}

// Independent closed-form solve of the unconstrained problem: least squares on the stacked
// residuals [sqrt(qy) (Phi xa + Theta U - r); sqrt(ru) (U - u_s); sqrt(rdu) (D U - e0 u_prev)],
// with Phi and Theta rebuilt here from the model by simulating unit responses.
Eigen::VectorXd least_squares_plan(const DiscreteModel& model, const MpcParams& p,
                                   const Eigen::VectorXd& xa, double r, double u_s, double u_prev) {
  const int n = model.states(), np = p.prediction_horizon, nc = p.control_horizon;
  // Simulate the augmented model y(U) = sum of responses; columns by finite superposition.
  auto predict = [&](const Eigen::VectorXd& x0, const Eigen::VectorXd& U) {
    Eigen::VectorXd x = x0.head(n);
    const double d = x0(n);
    Eigen::VectorXd y(np);
    for (int i = 0; i < np; ++i) {
      x = model.A * x + model.B * (U(std::min(i, nc - 1)) + d);
      y(i) = model.C.dot(x);
    }
    return y;
  };
  const Eigen::VectorXd y_free = predict(xa, Eigen::VectorXd::Zero(nc));
  Eigen::MatrixXd Th(np, nc);
  for (int j = 0; j < nc; ++j) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(nc);
    e(j) = 1.0;
    Th.col(j) = predict(Eigen::VectorXd::Zero(n + 1), e);
  }
  Eigen::MatrixXd Dm = Eigen::MatrixXd::Identity(nc, nc);
  for (int j = 1; j < nc; ++j) Dm(j, j - 1) = -1.0;
  Eigen::MatrixXd A(np + 2 * nc, nc);
  Eigen::VectorXd b(np + 2 * nc);
  A << std::sqrt(p.output_weight) * Th,
      std::sqrt(p.input_weight) * Eigen::MatrixXd::Identity(nc, nc),
      std::sqrt(p.input_rate_weight) * Dm;
  Eigen::VectorXd e0 = Eigen::VectorXd::Zero(nc);
  e0(0) = u_prev;
  b << std::sqrt(p.output_weight) * (Eigen::VectorXd::Constant(np, r) - y_free),
      std::sqrt(p.input_weight) * Eigen::VectorXd::Constant(nc, u_s),
      std::sqrt(p.input_rate_weight) * e0;
  return A.colPivHouseholderQr().solve(b);
}

TEST(Mpc, EqualsUnconstrainedLqSolutionWhenBoundsInactive) {
  const double rate = 250.0;
  MpcParams p = si_params();
  p.max_velocity_m_s = 10.0;  // finite (so the solver runs) but never reached
  p.min_velocity_m_s = -10.0;
  p.max_acceleration_m_s2 = 1e4;
  const DiscreteModel model = nominal_model(rate);
  Mpc mpc(model, p);
  ContactPlant plant({}, 1.0 / rate);
  double u_prev = 0.0, max_diff = 0.0, max_u = 0.0;
  for (int k = 0; k < 300; ++k) {
    const ForceCommand c = mpc.update(plant.measure(), {5.0}, 1.0 / rate);
    const Eigen::VectorXd ls = least_squares_plan(model, p, mpc.state().x_filtered, 5.0,
                                                  mpc.state().target_input_m_s, u_prev);
    max_diff = std::max(max_diff, (ls - mpc.state().plan_m_s).cwiseAbs().maxCoeff());
    max_diff = std::max(max_diff, std::abs(ls(0) - c.velocity_m_s));
    max_u = std::max(max_u, std::abs(c.velocity_m_s));
    EXPECT_EQ(mpc.state().qp_iterations, 0);
    u_prev = c.velocity_m_s;
    plant.apply(c.velocity_m_s);
  }
  std::printf(
      "[metrics] MPC vs least squares (bounds inactive): max |diff| %.2e m/s (max |u| "
      "%.2e)\n",
      max_diff, max_u);
  EXPECT_LT(max_diff, 1e-12 + 1e-9 * max_u);
}

}  // namespace
}  // namespace testbed::controllers::force
