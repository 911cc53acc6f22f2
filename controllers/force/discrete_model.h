#pragma once
// A discrete SISO state-space model of the force loop, for the model-based designs (LQG, MPC):
//   x_{k+1} = A x_k + B u_k,   y_k = C x_k      (u: velocity reference m/s, y: force N)
// Two sources:
//   * make_contact_servo_model: the arm as a first-order velocity servo (time constant tau) on a
//     spring-damper contact F = Ke x + De xdot, with d samples of input delay. Continuous states
//     [x, v]: xdot = v, vdot = (u - v)/tau, discretised exactly for a zero-order hold:
//       a = exp(-dt/tau), Phi = [1, tau (1 - a); 0, a], Gamma = [dt - tau (1 - a); 1 - a]
//     then augmented with the delay line [u_{k-1} .. u_{k-d}]; C = [Ke, De, 0 ..].
//     tau = 0 gives the ideal velocity servo (v = u held over the period).
//   * make_arx_model: A(q) y = B(q) u with a = [a1 .. an], b = [b1 .. bm] (b0 = 0, strictly
//     proper), e.g. the thesis's eq. 4.1, in observable canonical form:
//       A = [-a1 1 0 ..; -a2 0 1 ..; ..; -an 0 .. 0], B = [b1 .. bn]^T, C = [1 0 .. 0].
// steady_state_target solves [A - I, B; C, 0] [x_s; u_s] = [-B d; r] (least squares), the
// equilibrium that holds y = r under an input disturbance d.
#include <Eigen/Core>
#include <vector>

namespace testbed::controllers::force {

struct DiscreteModel {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::RowVectorXd C;
  double dt_s = 0.0;
  int states() const { return static_cast<int>(A.rows()); }
};

DiscreteModel make_contact_servo_model(double stiffness_N_m, double damping_N_s_m,
                                       double servo_time_constant_s, int delay_samples,
                                       double dt_s);

DiscreteModel make_arx_model(const std::vector<double>& a, const std::vector<double>& b,
                             double dt_s);

struct SteadyStateTarget {
  Eigen::VectorXd x;
  double u = 0.0;
};
SteadyStateTarget steady_state_target(const DiscreteModel& model, double reference,
                                      double input_disturbance = 0.0);

}  // namespace testbed::controllers::force
