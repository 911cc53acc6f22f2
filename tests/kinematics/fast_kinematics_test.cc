// The hand-unrolled UR5 and IRB120 kinematics against the reference DhChain and PoeChain, and
// their Jacobians against finite differences of the fast forward kinematics.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "kinematics/irb120_fast.h"
#include "kinematics/poe_chain.h"
#include "kinematics/robots.h"
#include "kinematics/ur5_fast.h"
#include "tests/kinematics/test_util.h"

namespace testbed::kinematics {
namespace {

using test::random_q;

constexpr int kCases = 10000;

struct Robot {
  RobotSpec spec;
  PoeChain poe;
  std::function<Eigen::Isometry3d(const Vector6d&)> fast_pose;
  std::function<Matrix6d(const Vector6d&, const Eigen::Vector3d&)> fast_jacobian;
};

Robot ur5() {
  return {ur5_spec(), ur5_poe(), ur5_flange_pose,
          [](const Vector6d& q, const Eigen::Vector3d& p) { return ur5_tool_jacobian(q, p); }};
}
Robot irb120() {
  return {irb120_spec(), PoeChain::from_dh(irb120_chain()), irb120_flange_pose,
          [](const Vector6d& q, const Eigen::Vector3d& p) { return irb120_tool_jacobian(q, p); }};
}

// A tool offset like the pen's, with a rotation that must not enter the Jacobian.
Eigen::Isometry3d tool_offset() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()));
  X.translation() = Eigen::Vector3d(0.01, -0.02, 0.15);
  return X;
}

void expect_pose_matches_references(const Robot& robot, const char* name) {
  std::mt19937 rng(14);
  double worst_dh = 0.0, worst_poe = 0.0;
  for (int k = 0; k < kCases; ++k) {
    const Vector6d q = random_q(robot.spec, rng);
    const Eigen::Isometry3d X_fast = robot.fast_pose(q);
    worst_dh = std::max(worst_dh, test::pose_max_abs_diff(X_fast, robot.spec.chain.flange_pose(q)));
    worst_poe = std::max(worst_poe, test::pose_max_abs_diff(X_fast, robot.poe.forward(q)));
  }
  test::report(std::string(name) + " fast FK vs DH, max entry diff", worst_dh);
  test::report(std::string(name) + " fast FK vs PoE, max entry diff", worst_poe);
  EXPECT_LT(worst_dh, 1e-12);
  EXPECT_LT(worst_poe, 1e-12);
}

void expect_jacobian_matches_dh(const Robot& robot, const char* name) {
  std::mt19937 rng(15);
  const Eigen::Isometry3d X_flange_tool = tool_offset();
  double worst_flange = 0.0, worst_tool = 0.0;
  for (int k = 0; k < kCases; ++k) {
    const Vector6d q = random_q(robot.spec, rng);
    const Matrix6d J_flange = robot.fast_jacobian(q, Eigen::Vector3d::Zero());
    const Matrix6d J_tool = robot.fast_jacobian(q, X_flange_tool.translation());
    worst_flange = std::max(
        worst_flange, (J_flange - robot.spec.chain.tool_jacobian(q, Eigen::Isometry3d::Identity()))
                          .cwiseAbs()
                          .maxCoeff());
    worst_tool =
        std::max(worst_tool,
                 (J_tool - robot.spec.chain.tool_jacobian(q, X_flange_tool)).cwiseAbs().maxCoeff());
  }
  test::report(std::string(name) + " fast Jacobian (flange) vs DH", worst_flange);
  test::report(std::string(name) + " fast Jacobian (tool) vs DH", worst_tool);
  EXPECT_LT(worst_flange, 1e-12);
  EXPECT_LT(worst_tool, 1e-12);
}

// Linear rows: d p_tool / dq; angular rows: the spatial twist's w of dX X^-1. Central
// differences of the fast FK itself, so this does not lean on DhChain.
void expect_jacobian_matches_finite_differences(const Robot& robot, const char* name) {
  std::mt19937 rng(16);
  const Eigen::Vector3d p_flange_tool = tool_offset().translation();
  constexpr double kH = 1e-6;
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const Vector6d q = random_q(robot.spec, rng);
    const Matrix6d J = robot.fast_jacobian(q, p_flange_tool);
    const Eigen::Matrix3d R = robot.fast_pose(q).linear();
    for (int i = 0; i < 6; ++i) {
      Vector6d qp = q, qm = q;
      qp[i] += kH;
      qm[i] -= kH;
      const Eigen::Isometry3d Xp = robot.fast_pose(qp), Xm = robot.fast_pose(qm);
      const Eigen::Vector3d v = ((Xp * p_flange_tool) - (Xm * p_flange_tool)) / (2.0 * kH);
      const Eigen::Matrix3d W = (Xp.linear() - Xm.linear()) / (2.0 * kH) * R.transpose();
      const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
      worst = std::max(worst, (J.col(i).head<3>() - v).cwiseAbs().maxCoeff());
      worst = std::max(worst, (J.col(i).tail<3>() - w).cwiseAbs().maxCoeff());
    }
  }
  test::report(std::string(name) + " fast Jacobian vs finite differences", worst);
  EXPECT_LT(worst, 1e-7);
}

TEST(Ur5Fast, FlangePoseMatchesDhAndPoe) { expect_pose_matches_references(ur5(), "UR5"); }
TEST(Ur5Fast, JacobianMatchesDhChain) { expect_jacobian_matches_dh(ur5(), "UR5"); }
TEST(Ur5Fast, JacobianMatchesFiniteDifferences) {
  expect_jacobian_matches_finite_differences(ur5(), "UR5");
}

TEST(Irb120Fast, FlangePoseMatchesDhAndPoe) { expect_pose_matches_references(irb120(), "IRB120"); }
TEST(Irb120Fast, JacobianMatchesDhChain) { expect_jacobian_matches_dh(irb120(), "IRB120"); }
TEST(Irb120Fast, JacobianMatchesFiniteDifferences) {
  expect_jacobian_matches_finite_differences(irb120(), "IRB120");
}

}  // namespace
}  // namespace testbed::kinematics
