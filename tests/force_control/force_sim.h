#pragma once
// Test-only plants for the force controllers, independent of the controllers' own models:
//   ContactPlant: the arm as a first-order velocity servo (time constant tau, exact solution over
//     each control period for the held command), a delay of d whole samples on the command, and a
//     unilateral spring-damper contact F = max(0, Ke x + De xdot) for x > 0 (0 off the surface),
//     with Gaussian measurement noise (fixed seed).
//   ArxPlant: the thesis's identified force loop, eq. 4.1 (Ts = 0.02 s):
//     y_k = 1.295 y_{k-1} - 0.003601 y_{k-2} - 0.2912 y_{k-3} + 0.09522 u_{k-2} + 0.04814 u_{k-3}
// simulate() runs controller and plant in a loop; metrics are taken on the noise-free force.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "analysis/step_metrics.h"
#include "controllers/force/force_types.h"

namespace testbed::controllers::force::test {

// Probe 2000 N/m in series with a 20000 N/m plate.
inline constexpr double kSeriesStiffness_N_m = 2000.0 * 20000.0 / (2000.0 + 20000.0);

struct ContactPlantParams {
  double stiffness_N_m = kSeriesStiffness_N_m;
  double damping_N_s_m = 10.0;
  double servo_time_constant_s = 0.02;
  int delay_samples = 1;
  double noise_std_N = 0.0;
  unsigned seed = 1;
};

class ContactPlant {
 public:
  ContactPlant(ContactPlantParams p, double dt_s)
      : p_(p), dt_(dt_s), queue_(p.delay_samples, 0.0), rng_(p.seed), noise_(0.0, 1.0) {}

  double force_N() const {
    if (x_ <= 0.0) return 0.0;
    return std::max(0.0, p_.stiffness_N_m * x_ + p_.damping_N_s_m * v_);
  }
  ForceMeasurement measure() {
    ForceMeasurement m;
    m.force_N = force_N() + p_.noise_std_N * noise_(rng_);
    m.has_motion = true;
    m.position_m = x_;
    m.velocity_m_s = v_;
    return m;
  }
  void apply(double u_m_s) {
    double u = u_m_s;
    if (!queue_.empty()) {
      queue_.push_back(u_m_s);
      u = queue_.front();
      queue_.pop_front();
    }
    const double tau = p_.servo_time_constant_s;
    if (tau <= 0.0) {
      x_ += u * dt_;
      v_ = u;
    } else {
      const double a = std::exp(-dt_ / tau);
      x_ += u * dt_ + (v_ - u) * tau * (1.0 - a);
      v_ = u + (v_ - u) * a;
    }
  }
  double position_m() const { return x_; }

 private:
  ContactPlantParams p_;
  double dt_;
  std::deque<double> queue_;
  double x_ = 0.0, v_ = 0.0;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_;
};

class ArxPlant {
 public:
  explicit ArxPlant(double noise_std_N = 0.0, unsigned seed = 1)
      : noise_std_(noise_std_N), rng_(seed), noise_(0.0, 1.0) {}
  double force_N() const { return y_[0]; }
  ForceMeasurement measure() {
    ForceMeasurement m;
    m.force_N = y_[0] + noise_std_ * noise_(rng_);
    return m;
  }
  void apply(double u) {
    // u_[0] = u_k; the next output uses u_{k-1}, u_{k-2} relative to the new index.
    const double y_next =
        1.295 * y_[0] - 0.003601 * y_[1] - 0.2912 * y_[2] + 0.09522 * u_[0] + 0.04814 * u_[1];
    // shift: new y_{k+1} uses u_{k-1} (b at lag 2) and u_{k-2} (lag 3)
    u_[1] = u_[0];
    u_[0] = u;
    y_[2] = y_[1];
    y_[1] = y_[0];
    y_[0] = y_next;
  }

 private:
  double y_[3] = {0, 0, 0};
  double u_[2] = {0, 0};  // u_{k-1}, u_{k-2} relative to the output being computed
  double noise_std_;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_;
};

struct Trace {
  std::vector<double> t_s, force_N, reference_N, command_m_s;
  std::vector<ControlStatus> status;
  double max_abs_force_N() const {
    double m = 0.0;
    for (double f : force_N) m = std::max(m, std::abs(f));
    return m;
  }
};

// reference(t) -> F_r. Samples t_k = k dt for k < duration/dt.
template <class Controller, class Plant>
Trace simulate(Controller& controller, Plant& plant, const std::function<double(double)>& reference,
               double duration_s, double dt_s) {
  Trace tr;
  const int n = static_cast<int>(std::lround(duration_s / dt_s));
  for (int k = 0; k < n; ++k) {
    const double t = k * dt_s;
    const ForceMeasurement m = plant.measure();
    const double r = reference(t);
    const ForceCommand c = controller.update(m, ForceReference{r}, dt_s);
    tr.t_s.push_back(t);
    tr.force_N.push_back(plant.force_N());
    tr.reference_N.push_back(r);
    tr.command_m_s.push_back(c.velocity_m_s);
    tr.status.push_back(c.status);
    plant.apply(c.velocity_m_s);
    if (!std::isfinite(plant.force_N()) || std::abs(plant.force_N()) > 1e6) break;
  }
  return tr;
}

inline analysis::StepMetrics step_metrics(const Trace& tr, double y0, double y1) {
  return analysis::compute_step_metrics(tr.t_s, tr.force_N, y0, y1);
}

inline void print_metrics(const std::string& what, const analysis::StepMetrics& m) {
  std::printf(
      "[metrics] %-44s rise10-90 %.3f s  rise5-95 %.3f s  OS %.2f %%  ts5 %.3f s  "
      "ts2 %.3f s  ess %.2e N\n",
      what.c_str(), m.rise_time_10_90_s, m.rise_time_5_95_s, m.overshoot_percent,
      m.settling_time_5_s, m.settling_time_2_s, m.steady_state_error);
}

// The response as measured on these deterministic plants (no noise unless a seed is given, and
// then a fixed one), to the resolution it is printed: rise time within 1 ms, overshoot within
// 0.05 %, 2 % settling on the same sample (+- half a control period). A change to a controller
// that moves one of them by more fails, and must say why in the figure it updates.
struct PublishedStep {
  double rise_10_90_s;
  double overshoot_percent;
  double settling_2_s;
};

inline void expect_step_metrics(const analysis::StepMetrics& m, const PublishedStep& want,
                                double dt_s, const std::string& what) {
  EXPECT_NEAR(m.rise_time_10_90_s, want.rise_10_90_s, 1e-3) << what << ": rise 10-90";
  EXPECT_NEAR(m.overshoot_percent, want.overshoot_percent, 0.05) << what << ": overshoot";
  EXPECT_NEAR(m.settling_time_2_s, want.settling_2_s, 0.5 * dt_s) << what << ": settling 2 %";
}

// Stable = bounded and settled within 2 % by the end with small steady-state error.
inline bool settled(const analysis::StepMetrics& m, double max_settling_s) {
  return std::isfinite(m.settling_time_2_s) && m.settling_time_2_s <= max_settling_s &&
         std::abs(m.steady_state_error) < 0.05;
}

}  // namespace testbed::controllers::force::test
