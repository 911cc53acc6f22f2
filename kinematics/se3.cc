#include "kinematics/se3.h"

#include <cmath>

namespace testbed::kinematics {
namespace {

// Below this angle the closed-form coefficients lose digits to cancellation (or divide 0 by
// 0); their Taylor series truncated after the theta^4 term are exact to rounding there.
constexpr double kSmallAngleRad = 1e-4;

// Below cos(theta) = -0.9 (theta > ~2.69 rad) the axis is taken from the symmetric part of R,
// whose size is 1 - cos(theta) ~ 2, instead of the skew part, whose size sin(theta) -> 0 at pi.
constexpr double kNearPiCos = -0.9;

}  // namespace

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d W;
  W << 0.0, -w.z(), w.y(),  //
      w.z(), 0.0, -w.x(),   //
      -w.y(), w.x(), 0.0;
  return W;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& W) {
  return 0.5 * Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}

Eigen::Matrix4d hat(const Vector6d& xi) {
  Eigen::Matrix4d Xi = Eigen::Matrix4d::Zero();
  Xi.topLeftCorner<3, 3>() = hat(Eigen::Vector3d(xi.tail<3>()));
  Xi.topRightCorner<3, 1>() = xi.head<3>();
  return Xi;
}

Vector6d vee(const Eigen::Matrix4d& Xi) {
  Vector6d xi;
  xi.head<3>() = Xi.topRightCorner<3, 1>();
  xi.tail<3>() = vee(Eigen::Matrix3d(Xi.topLeftCorner<3, 3>()));
  return xi;
}

Eigen::Matrix3d so3_exp(const Eigen::Vector3d& w_rad) {
  const double theta = w_rad.norm();
  const double theta2 = theta * theta;
  double a = 0.0;  // sin(theta) / theta
  double b = 0.0;  // (1 - cos(theta)) / theta^2
  if (theta < kSmallAngleRad) {
    a = 1.0 - theta2 / 6.0 + theta2 * theta2 / 120.0;
    b = 0.5 - theta2 / 24.0 + theta2 * theta2 / 720.0;
  } else {
    a = std::sin(theta) / theta;
    const double s = std::sin(0.5 * theta);  // 1 - cos = 2 sin^2(theta/2): no cancellation
    b = 2.0 * s * s / theta2;
  }
  const Eigen::Matrix3d W = hat(w_rad);
  return Eigen::Matrix3d::Identity() + a * W + b * W * W;
}

Eigen::Vector3d so3_log(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d s = vee(R);  // = sin(theta) * axis
  const double sin_theta = s.norm();
  const double cos_theta = 0.5 * (R.trace() - 1.0);
  const double theta = std::atan2(sin_theta, cos_theta);
  if (cos_theta < kNearPiCos) {
    // (R + R^T)/2 - cos(theta) I = (1 - cos(theta)) n n^T: its largest diagonal entry gives the
    // best-conditioned column, which is n up to scale and sign.
    const Eigen::Matrix3d B = 0.5 * (R + R.transpose()) - cos_theta * Eigen::Matrix3d::Identity();
    Eigen::Index k = 0;
    B.diagonal().maxCoeff(&k);
    Eigen::Vector3d n = B.col(k).normalized();
    if (n.dot(s) < 0.0) n = -n;  // sin(theta) > 0 on (0, pi): the skew part fixes the sign
    return theta * n;
  }
  const double theta_over_sin =
      theta < kSmallAngleRad ? 1.0 + theta * theta / 6.0 : theta / sin_theta;
  return theta_over_sin * s;
}

Eigen::Isometry3d se3_exp(const Vector6d& xi) {
  const Eigen::Vector3d v = xi.head<3>();
  const Eigen::Vector3d w = xi.tail<3>();
  const double theta = w.norm();
  const double theta2 = theta * theta;
  double b = 0.0;  // (1 - cos(theta)) / theta^2
  double c = 0.0;  // (theta - sin(theta)) / theta^3
  if (theta < kSmallAngleRad) {
    b = 0.5 - theta2 / 24.0 + theta2 * theta2 / 720.0;
    c = 1.0 / 6.0 - theta2 / 120.0 + theta2 * theta2 / 5040.0;
  } else {
    const double s = std::sin(0.5 * theta);
    b = 2.0 * s * s / theta2;
    c = (theta - std::sin(theta)) / (theta2 * theta);
  }
  const Eigen::Matrix3d W = hat(w);
  const Eigen::Matrix3d W2 = W * W;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = so3_exp(w);
  X.translation() = (Eigen::Matrix3d::Identity() + b * W + c * W2) * v;
  return X;
}

Vector6d se3_log(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d w = so3_log(X.linear());
  const double theta = w.norm();
  const double theta2 = theta * theta;
  // V^-1 = I - W/2 + d W^2 with d = (1 - (theta/2) cot(theta/2)) / theta^2 (finite at pi).
  double d = 0.0;
  if (theta < kSmallAngleRad) {
    d = 1.0 / 12.0 + theta2 / 720.0 + theta2 * theta2 / 30240.0;
  } else {
    const double half = 0.5 * theta;
    d = (1.0 - half * std::cos(half) / std::sin(half)) / theta2;
  }
  const Eigen::Matrix3d W = hat(w);
  Vector6d xi;
  xi.head<3>() = (Eigen::Matrix3d::Identity() - 0.5 * W + d * W * W) * X.translation();
  xi.tail<3>() = w;
  return xi;
}

Matrix6d adjoint(const Eigen::Isometry3d& X_a_b) {
  const Eigen::Matrix3d R = X_a_b.linear();
  Matrix6d Ad = Matrix6d::Zero();
  Ad.topLeftCorner<3, 3>() = R;
  Ad.topRightCorner<3, 3>() = hat(Eigen::Vector3d(X_a_b.translation())) * R;
  Ad.bottomRightCorner<3, 3>() = R;
  return Ad;
}

Vector6d body_error_twist(const Eigen::Isometry3d& X_base_cur,
                          const Eigen::Isometry3d& X_base_des) {
  return se3_log(X_base_cur.inverse() * X_base_des);
}

}  // namespace testbed::kinematics
