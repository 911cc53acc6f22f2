#pragma once
// Shared helpers for the kinematics tests: seeded random joints and finite differences.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <functional>
#include <iostream>
#include <random>
#include <string>

#include "kinematics/robots.h"
#include "kinematics/se3.h"

namespace testbed::kinematics::test {

constexpr int kRandomCases = 2000;

// Uniform joints within the UR5's limits (+-2 pi, elbow +-pi).
inline Eigen::VectorXd random_ur5_q(std::mt19937& rng) {
  static const RobotSpec spec = ur5_spec();
  Eigen::VectorXd q(6);
  for (int i = 0; i < 6; ++i) {
    std::uniform_real_distribution<double> u(spec.q_min_rad[i], spec.q_max_rad[i]);
    q[i] = u(rng);
  }
  return q;
}

// Uniform joints within a robot's limits.
inline Vector6d random_q(const RobotSpec& spec, std::mt19937& rng) {
  Vector6d q;
  for (int i = 0; i < 6; ++i) {
    q[i] = std::uniform_real_distribution<double>(spec.q_min_rad[i], spec.q_max_rad[i])(rng);
  }
  return q;
}

// Largest entry-wise difference of two poses (rotation entries and translation in m).
inline double pose_max_abs_diff(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

// Angle (rad) of the rotation between two poses' orientations.
inline double rotation_angle_rad(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  return so3_log(R_a.transpose() * R_b).norm();
}

// Central finite differences of X(q): the spatial (dX X^-1) and body (X^-1 dX) velocity twists
// per unit joint rate, one column per joint. Reads only the matrix entries, not our se3 log.
struct FdJacobians {
  Eigen::Matrix<double, 6, Eigen::Dynamic> spatial, body;
};
inline FdJacobians fd_jacobians(const std::function<Eigen::Isometry3d(const Eigen::VectorXd&)>& f,
                                const Eigen::VectorXd& q, double h = 1e-6) {
  const Eigen::Isometry3d X = f(q);
  const Eigen::Matrix4d X_inv = X.inverse().matrix();
  FdJacobians J{Eigen::Matrix<double, 6, Eigen::Dynamic>(6, q.size()),
                Eigen::Matrix<double, 6, Eigen::Dynamic>(6, q.size())};
  for (int i = 0; i < q.size(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::Matrix4d dX = (f(qp).matrix() - f(qm).matrix()) / (2.0 * h);
    J.spatial.col(i) = vee(Eigen::Matrix4d(dX * X_inv));
    J.body.col(i) = vee(Eigen::Matrix4d(X_inv * dX));
  }
  return J;
}

// Prints a measured figure so the test log carries the achieved accuracy, not only pass/fail.
inline void report(const std::string& what, double value) {
  std::cout << "[ measured ] " << what << " = " << value << "\n";
  ::testing::Test::RecordProperty(what, std::to_string(value));
}

}  // namespace testbed::kinematics::test
