#pragma once
// Bias estimation and gravity compensation of a 6-axis force/torque sensor (thesis 2.4, after
// Vougioukas 2001). The reading at a static, contact-free orientation R_i = R_world_sensor is
//
//   F_i = b_F + m g_si,          g_si = R_i^T g_I,   g_I = [0, 0, -g]^T        (2.7, 2.12)
//   tau_i = b_tau + m r x g_si = b_tau + m A_i r,   A_i = -[g_si]_x            (2.13, 2.15)
//
// with b_F, b_tau the force and torque bias (sensor frame), m the tool mass and r its centre of
// mass in the sensor frame.
//
// Bias (2.4.2, second approach): for a pair (i, j) of opposite orientations, g_sj = -g_si, the
// gravity terms cancel, so b = (1 / P) sum_pairs (w_i + w_j) / 2 for both F and tau.
//
// Mass and centre of mass: first the thesis's closed forms with the bias removed,
//   m = G^T (F - b_F) / (G^T G)                                                       (2.12)
//   r = (1 / m) (A^T A)^{-1} A^T (T - b_tau)                                          (2.14)
// (G, F, T stacked over the K orientations, A the stacked A_i), then a joint Ceres least-squares
// fit over all orientations of sum_i |F_i - b_F - m g_si|^2 + |tau_i - b_tau - m r x g_si|^2
// starting there, in (m, r) with the bias held at the pair estimate, or in (b_F, b_tau, m, r)
// when no pairs are given. The model is linear in (b_F, m) and (b_tau, m r), so the minimum is
// unique whenever the design is full rank and does not depend on the relative weight of force
// and torque residuals (each block has its own free parameters).
//
// Compensation (2.16): F_c = F - b_F - m R^T g_I, tau_c = tau - b_tau - m r x (R^T g_I).
#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace testbed::sensing {

inline constexpr double kStandardGravityMps2 = 9.81;  // the thesis's g

// One static, contact-free F/T reading at a known sensor orientation.
struct FtSample {
  Eigen::Matrix3d rotation_world_sensor = Eigen::Matrix3d::Identity();
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_nm = Eigen::Vector3d::Zero();
};

struct Wrench {
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_nm = Eigen::Vector3d::Zero();
};

class GravityCompensation {
 public:
  struct FitReport {
    std::size_t pairs_used = 0;  // 0: the bias was fitted jointly by Ceres
    bool ceres_converged = false;
    int ceres_iterations = 0;
    double linear_mass_kg = 0.0;  // eq. 2.12, before the Ceres refinement
    Eigen::Vector3d linear_centre_of_mass_m = Eigen::Vector3d::Zero();  // eq. 2.14
    double force_residual_rms_n = 0.0;  // over all samples and axes, after the fit
    double torque_residual_rms_nm = 0.0;
  };

  GravityCompensation() = default;
  GravityCompensation(const Wrench& bias, double mass_kg, const Eigen::Vector3d& centre_of_mass_m,
                      double gravity_mps2 = kStandardGravityMps2);

  // Estimates bias, mass and centre of mass from samples. opposite_pairs index into samples;
  // each pair must satisfy |g_si + g_sj| <= opposite_tolerance * g. With no pairs the bias is
  // fitted jointly (needs three gravity directions whose tips are not on one line, so that the
  // differences g_si - g_sj span a plane). Throws std::invalid_argument for non-rotations, bad
  // indices, non-opposite pairs, a rank-deficient design, or a mass <= 1e-6 kg.
  static GravityCompensation estimate(
      const std::vector<FtSample>& samples,
      const std::vector<std::pair<std::size_t, std::size_t>>& opposite_pairs,
      double gravity_mps2 = kStandardGravityMps2, FitReport* report = nullptr,
      double opposite_tolerance = 1e-3);

  // Pairs (i, j), i < j, of samples with opposite gravity directions in the sensor frame
  // (|g_si + g_sj| <= tolerance * g), each sample used at most once, greedy in index order.
  static std::vector<std::pair<std::size_t, std::size_t>> find_opposite_pairs(
      const std::vector<FtSample>& samples, double tolerance = 1e-3);

  // Gravity wrench in the sensor frame, F_g of eq. 2.16 (without the bias).
  Wrench gravity_wrench(const Eigen::Matrix3d& rotation_world_sensor) const;
  // Measured minus bias minus gravity wrench.
  Wrench compensate(const Eigen::Matrix3d& rotation_world_sensor, const Wrench& measured) const;

  const Wrench& bias() const { return bias_; }
  double mass_kg() const { return mass_kg_; }
  const Eigen::Vector3d& centre_of_mass_m() const { return centre_of_mass_m_; }
  double gravity_mps2() const { return gravity_mps2_; }

 private:
  Wrench bias_;
  double mass_kg_ = 0.0;
  Eigen::Vector3d centre_of_mass_m_ = Eigen::Vector3d::Zero();
  double gravity_mps2_ = kStandardGravityMps2;
};

}  // namespace testbed::sensing
