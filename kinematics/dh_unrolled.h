#pragma once
// Building blocks for hand-unrolled standard-DH chains with compile-time constants (the UR5 and
// IRB120 fast kinematics). Each link is A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i), as in
// DhChain, with alpha_i in {0, +pi/2, -pi/2} and a_i, d_i template constants, so that the
// rotation by alpha is a column swap and zero lengths cost nothing (0.0 * x cannot be folded
// away by the compiler under IEEE rules; `if constexpr` can). Internal to kinematics/.
#include <Eigen/Core>
#include <cmath>

#include "kinematics/dh_chain.h"  // Vector6d, Matrix6d

namespace testbed::kinematics::dh_unrolled {

// Pose of DH frame i in the base frame; R's columns are the frame's x, y, z axes.
struct Frame {
  Eigen::Matrix3d R;
  Eigen::Vector3d p_m;
};

// cos and sin of one joint angle, computed once (gcc merges the pair into one sincos call).
struct CosSin {
  double c, s;
};
inline CosSin cos_sin(double theta_rad) { return {std::cos(theta_rad), std::sin(theta_rad)}; }

// Frame i from frame i-1: F <- F * A(theta) with kSinAlpha = sin(alpha) in {0, 1, -1}.
template <int kSinAlpha, double kA_m, double kD_m>
inline void step(Frame& F, CosSin t) {
  static_assert(kSinAlpha == 0 || kSinAlpha == 1 || kSinAlpha == -1);
  const Eigen::Vector3d x = t.c * F.R.col(0) + t.s * F.R.col(1);
  const Eigen::Vector3d y = t.c * F.R.col(1) - t.s * F.R.col(0);
  const Eigen::Vector3d z = F.R.col(2);
  // Translation R_prev (a c, a s, d) = a x + d z, before the columns change.
  if constexpr (kD_m != 0.0) F.p_m += kD_m * z;
  if constexpr (kA_m != 0.0) F.p_m += kA_m * x;
  F.R.col(0) = x;
  if constexpr (kSinAlpha == 0) {
    F.R.col(1) = y;
  } else if constexpr (kSinAlpha == 1) {  // Rx(pi/2): y' = z, z' = -y
    F.R.col(1) = z;
    F.R.col(2) = -y;
  } else {  // Rx(-pi/2): y' = -z, z' = y
    F.R.col(1) = -z;
    F.R.col(2) = y;
  }
}

// Frame 1 from the base: A_1 alone (the base frame is the identity).
template <int kSinAlpha, double kA_m, double kD_m>
inline Frame first(CosSin t) {
  Frame F;
  F.R.setIdentity();
  F.p_m.setZero();
  step<kSinAlpha, kA_m, kD_m>(F, t);
  return F;
}

// One revolute DH link; kOffsetQuarterTurns = theta_offset / (pi/2), 0 or -1 (theta = q - pi/2:
// cos theta = sin q, sin theta = -cos q, without rounding the angle a second time).
template <int kSinAlpha, double kA_m, double kD_m, int kOffsetQuarterTurns = 0>
struct Link {
  static_assert(kOffsetQuarterTurns == 0 || kOffsetQuarterTurns == -1);
  static CosSin angle(double q_rad) {
    const CosSin t = cos_sin(q_rad);
    if constexpr (kOffsetQuarterTurns == -1) return {t.s, -t.c};
    return t;
  }
  static Frame first(double q_rad) {
    return dh_unrolled::first<kSinAlpha, kA_m, kD_m>(angle(q_rad));
  }
  static void apply(Frame& F, double q_rad) { step<kSinAlpha, kA_m, kD_m>(F, angle(q_rad)); }
};

// A 6-joint chain of Links, expanded at compile time (fold expressions, no loop over a table).
template <class L1, class... Rest>
struct Chain {
  static_assert(sizeof...(Rest) == 5, "Matrix6d / Vector6d: six joints");

  static Frame flange_frame(const Vector6d& q_rad) {
    Frame F = L1::first(q_rad[0]);
    int i = 1;
    (Rest::apply(F, q_rad[i++]), ...);
    return F;
  }

  static Eigen::Isometry3d flange_pose(const Vector6d& q_rad) {
    const Frame F = flange_frame(q_rad);
    Eigen::Isometry3d X_base_flange;
    X_base_flange.linear() = F.R;
    X_base_flange.translation() = F.p_m;
    X_base_flange.makeAffine();
    return X_base_flange;
  }

  // DhChain::tool_jacobian's convention: joint i turns about z_{i-1} through p_{i-1}.
  static Matrix6d tool_jacobian(const Vector6d& q_rad, const Eigen::Vector3d& p_flange_tool_m) {
    Eigen::Vector3d z[6], p[6];  // frames 0..5
    z[0] = Eigen::Vector3d::UnitZ();
    p[0] = Eigen::Vector3d::Zero();
    Frame F = L1::first(q_rad[0]);
    int i = 1;
    ((z[i] = F.R.col(2), p[i] = F.p_m, Rest::apply(F, q_rad[i]), ++i), ...);
    const Eigen::Vector3d p_base_tool = F.p_m + F.R * p_flange_tool_m;
    Matrix6d J;
    for (int j = 0; j < 6; ++j) {  // fixed trip count: unrolled by the compiler
      J.col(j).head<3>() = z[j].cross(p_base_tool - p[j]);
      J.col(j).tail<3>() = z[j];
    }
    return J;
  }
};

}  // namespace testbed::kinematics::dh_unrolled
