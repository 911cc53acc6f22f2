#include "kinematics/poe_chain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "kinematics/dh_chain.h"
#include "kinematics/robots.h"
#include "tests/kinematics/test_util.h"

namespace testbed::kinematics {
namespace {

using test::kRandomCases;
using test::report;

// UR's published DH lengths (m), written out here only to pin ur5_poe()'s zero pose by hand.
constexpr double kD1 = 0.089159, kA2 = -0.425, kA3 = -0.39225, kD4 = 0.10915, kD5 = 0.09465,
                 kD6 = 0.0823;

Vector6d revolute_twist(const Eigen::Vector3d& w, const Eigen::Vector3d& q) {
  Vector6d xi;
  xi << -w.cross(q), w;
  return xi;
}

TEST(PoeChain, Ur5ZeroPoseTwistsAreTheDhAxes) {
  // DH zero (arm stretched along -x): axis i is z_{i-1} through the origin of DH frame i-1.
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), y = Eigen::Vector3d::UnitY();
  const Vector6d expected[6] = {
      revolute_twist(z, Eigen::Vector3d::Zero()),
      revolute_twist(-y, Eigen::Vector3d(0.0, 0.0, kD1)),
      revolute_twist(-y, Eigen::Vector3d(kA2, 0.0, kD1)),
      revolute_twist(-y, Eigen::Vector3d(kA2 + kA3, 0.0, kD1)),
      revolute_twist(-z, Eigen::Vector3d(kA2 + kA3, -kD4, kD1)),
      revolute_twist(-y, Eigen::Vector3d(kA2 + kA3, -kD4, kD1 - kD5)),
  };
  const PoeChain poe = ur5_poe();
  ASSERT_EQ(poe.dof(), 6);
  for (int i = 0; i < 6; ++i) {
    EXPECT_LT((poe.twist(i) - expected[i]).norm(), 1e-15) << "joint " << i + 1;
  }
  const Eigen::Vector3d p_base_tool0_zero(kA2 + kA3, -kD4 - kD6, kD1 - kD5);
  EXPECT_LT((poe.X_base_tool_zero().translation() - p_base_tool0_zero).norm(), 1e-15);
  const Eigen::Matrix3d R_expected =
      Eigen::AngleAxisd(std::numbers::pi / 2.0, Eigen::Vector3d::UnitX()).matrix();
  EXPECT_LT((poe.X_base_tool_zero().linear() - R_expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(PoeChain, Ur5PoeEqualsDhOnRandomJoints) {
  std::mt19937 rng(11);
  const PoeChain poe = ur5_poe();
  const DhChain dh = ur5_chain();
  double worst = 0.0;
  for (int k = 0; k < kRandomCases; ++k) {
    const Eigen::VectorXd q = test::random_ur5_q(rng);
    worst = std::max(worst, test::pose_max_abs_diff(poe.forward(q), dh.flange_pose(q)));
  }
  report("PoE vs DH pose max abs (m, rotation entries)", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(PoeChain, ForwardIsTheProductOfSe3Exponentials) {
  // forward() uses a unit-axis shortcut; the generic se3_exp must give the same product.
  std::mt19937 rng(16);
  const PoeChain poe = ur5_poe();
  double worst = 0.0;
  for (int k = 0; k < kRandomCases; ++k) {
    const Eigen::VectorXd q = test::random_ur5_q(rng);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 6; ++i) X = X * se3_exp(Vector6d(poe.twist(i) * q[i]));
    worst = std::max(worst, test::pose_max_abs_diff(X * poe.X_base_tool_zero(), poe.forward(q)));
  }
  report("PoE forward vs product of se3_exp max abs", worst);
  EXPECT_LT(worst, 1e-13);
}

TEST(PoeChain, SpatialAndBodyJacobiansMatchFiniteDifferences) {
  std::mt19937 rng(12);
  const PoeChain poe = ur5_poe();
  auto fk = [&](const Eigen::VectorXd& q) { return poe.forward(q); };
  double worst_s = 0.0, worst_b = 0.0;
  for (int k = 0; k < kRandomCases; ++k) {
    const Eigen::VectorXd q = test::random_ur5_q(rng);
    const test::FdJacobians fd = test::fd_jacobians(fk, q);
    worst_s = std::max(worst_s, (poe.spatial_jacobian(q) - fd.spatial).cwiseAbs().maxCoeff());
    worst_b = std::max(worst_b, (poe.body_jacobian(q) - fd.body).cwiseAbs().maxCoeff());
  }
  report("spatial Jacobian vs central FD max abs", worst_s);
  report("body Jacobian vs central FD max abs", worst_b);
  EXPECT_LT(worst_s, 1e-6);
  EXPECT_LT(worst_b, 1e-6);
}

TEST(PoeChain, BodyJacobianIsAdjointOfSpatialJacobian) {
  std::mt19937 rng(13);
  const PoeChain poe = ur5_poe();
  double worst = 0.0;
  for (int k = 0; k < kRandomCases; ++k) {
    const Eigen::VectorXd q = test::random_ur5_q(rng);
    const Eigen::Isometry3d X_base_tool = poe.forward(q);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J_s = poe.spatial_jacobian(q);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J_b = poe.body_jacobian(q);
    for (int i = 0; i < 6; ++i) {
      const Vector6d col = adjoint(X_base_tool.inverse()) * J_s.col(i);
      worst = std::max(worst, (J_b.col(i) - col).cwiseAbs().maxCoeff());
    }
  }
  report("J_b - Ad(X^-1) J_s max abs", worst);
  EXPECT_LT(worst, 1e-13);
}

TEST(PoeChain, SpatialJacobianShiftedToTheToolIsTheGeometricJacobian) {
  // Geometric linear rows = velocity of the tool origin p = v_s + w x p.
  std::mt19937 rng(14);
  const PoeChain poe = ur5_poe();
  const DhChain dh = ur5_chain();
  double worst = 0.0;
  for (int k = 0; k < kRandomCases; ++k) {
    const Eigen::VectorXd q = test::random_ur5_q(rng);
    const Eigen::Vector3d p = poe.forward(q).translation();
    Matrix6d shift = Matrix6d::Identity();
    shift.topRightCorner<3, 3>() = -hat(p);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J_geo = shift * poe.spatial_jacobian(q);
    worst = std::max(
        worst, (J_geo - dh.tool_jacobian(q, Eigen::Isometry3d::Identity())).cwiseAbs().maxCoeff());
  }
  report("shifted J_s vs DhChain::tool_jacobian max abs", worst);
  EXPECT_LT(worst, 1e-13);
}

TEST(DhChain, ToolJacobianMatchesFiniteDifferences) {
  // A pen-like tool off the flange axis, so the tool-point lever arm is exercised.
  std::mt19937 rng(15);
  const DhChain dh = ur5_chain();
  Eigen::Isometry3d X_flange_tool = Eigen::Isometry3d::Identity();
  X_flange_tool.translation() = Eigen::Vector3d(0.02, -0.01, 0.15);
  X_flange_tool.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  auto fk = [&](const Eigen::VectorXd& q) { return dh.tool_pose(q, X_flange_tool); };
  const double h = 1e-6;
  double worst_v = 0.0, worst_w = 0.0;
  for (int k = 0; k < kRandomCases; ++k) {
    const Eigen::VectorXd q = test::random_ur5_q(rng);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J = dh.tool_jacobian(q, X_flange_tool);
    const test::FdJacobians fd = test::fd_jacobians(fk, q, h);
    for (int i = 0; i < 6; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Vector3d v = (fk(qp).translation() - fk(qm).translation()) / (2.0 * h);
      worst_v = std::max(worst_v, (J.col(i).head<3>() - v).cwiseAbs().maxCoeff());
      worst_w = std::max(worst_w,
                         (J.col(i).tail<3>() - fd.spatial.col(i).tail<3>()).cwiseAbs().maxCoeff());
    }
  }
  report("DhChain::tool_jacobian linear vs FD max abs", worst_v);
  report("DhChain::tool_jacobian angular vs FD max abs", worst_w);
  EXPECT_LT(worst_v, 1e-6);
  EXPECT_LT(worst_w, 1e-6);
}

TEST(PoeChain, RejectsBadInput) {
  EXPECT_THROW(PoeChain({}, Eigen::Isometry3d::Identity()), std::invalid_argument);
  Vector6d not_unit = Vector6d::Zero();
  not_unit[5] = 2.0;
  EXPECT_THROW(PoeChain({not_unit}, Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_THROW(ur5_poe().forward(Eigen::VectorXd::Zero(5)), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::kinematics
