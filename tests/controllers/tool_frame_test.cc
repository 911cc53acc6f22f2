// ToolFrame and the helpers the seed controllers share, against the independent DhChain.
#include "controllers/tool_frame.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "kinematics/manipulability.h"
#include "kinematics/robots.h"

namespace testbed::controllers {
namespace {

Eigen::Isometry3d pen_offset() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 0.01, -0.02, 0.12;
  X.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  return X;
}

Eigen::VectorXd random_q(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  Eigen::VectorXd q(6);
  for (Eigen::Index i = 0; i < 6; ++i) q[i] = angle(rng);
  return q;
}

TEST(ToolFrame, PoseAndBodyJacobianMatchTheDhChain) {
  const ToolFrame tool(pen_offset());
  const kinematics::DhChain chain = kinematics::ur5_chain();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = random_q(rng);
    const Eigen::Isometry3d X = chain.tool_pose(q, pen_offset());
    EXPECT_TRUE(tool.X_base_tool(q).isApprox(X, 1e-12));
    // Body twist of the tool = [R^T v_origin; R^T w] with the geometric Jacobian's [v; w].
    kinematics::Matrix6d R_T = kinematics::Matrix6d::Zero();
    R_T.topLeftCorner<3, 3>() = X.linear().transpose();
    R_T.bottomRightCorner<3, 3>() = X.linear().transpose();
    const kinematics::Matrix6d J_b = R_T * chain.tool_jacobian(q, pen_offset());
    EXPECT_LT((tool.body_jacobian_tool(q) - J_b).cwiseAbs().maxCoeff(), 1e-12);
    // |det J| does not depend on the tool frame nor on the form (Ad has det 1).
    const double det_flange = kinematics::jacobian_determinant(tool.body_jacobian_flange(q));
    EXPECT_NEAR(kinematics::jacobian_determinant(tool.body_jacobian_tool(q)), det_flange, 1e-12);
    EXPECT_NEAR(
        kinematics::jacobian_determinant(chain.tool_jacobian(q, Eigen::Isometry3d::Identity())),
        det_flange, 1e-12);
  }
}

// The factorisation quoted in tool_frame.h, with UR's signed DH lengths.
TEST(ToolFrame, DeterminantFactorsIntoElbowWristAndShoulderTerms) {
  const ToolFrame tool(pen_offset());
  const double a2 = -0.425, a3 = -0.39225, d5 = 0.09465;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = random_q(rng);
    const double expected =
        a2 * a3 * std::sin(q[2]) * std::sin(q[4]) *
        (a2 * std::cos(q[1]) + a3 * std::cos(q[1] + q[2]) + d5 * std::sin(q[1] + q[2] + q[3]));
    EXPECT_NEAR(kinematics::jacobian_determinant(tool.body_jacobian_flange(q)), expected, 1e-12);
  }
}

TEST(ToolFrame, FlangeForToolInvertsTheOffset) {
  const ToolFrame tool(pen_offset());
  std::mt19937 rng(3);
  const Eigen::VectorXd q = random_q(rng);
  const Eigen::Isometry3d X_base_flange = kinematics::ur5_chain().flange_pose(q);
  EXPECT_TRUE(tool.X_base_flange_for(tool.X_base_tool(q)).isApprox(X_base_flange, 1e-12));
}

TEST(ToolFrameHelpers, FeedForwardIsTheBodyTwistAtZeroError) {
  ToolReference ref;
  ref.X_base_tool = Eigen::Translation3d(0.4, -0.1, 0.2) *
                    Eigen::AngleAxisd(0.7, Eigen::Vector3d(0, 1, 1).normalized());
  ref.V_base_tool << 0.02, -0.01, 0.03, 0.1, -0.2, 0.3;
  const kinematics::Vector6d V = body_feed_forward(ref, ref.X_base_tool);
  const Eigen::Matrix3d R_T = ref.X_base_tool.linear().transpose();
  EXPECT_LT((V.head<3>() - R_T * ref.V_base_tool.head<3>()).norm(), 1e-15);
  EXPECT_LT((V.tail<3>() - R_T * ref.V_base_tool.tail<3>()).norm(), 1e-15);
  // Off the reference: the reference's rigid velocity field at the current origin.
  Eigen::Isometry3d X_cur = ref.X_base_tool;
  X_cur.translation() += Eigen::Vector3d(0.1, 0.0, 0.0);
  const kinematics::Vector6d V_off = body_feed_forward(ref, X_cur);
  const Eigen::Vector3d v_at_cur =
      ref.V_base_tool.head<3>() + ref.V_base_tool.tail<3>().cross(Eigen::Vector3d(0.1, 0, 0));
  EXPECT_LT((V_off.head<3>() - R_T * v_at_cur).norm(), 1e-15);
}

TEST(ToolFrameHelpers, PropagateIsExactForConstantVelocity) {
  ToolReference ref;
  ref.X_base_tool =
      Eigen::Translation3d(0.4, -0.1, 0.2) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX());
  ref.V_base_tool << 0.02, 0.0, -0.01, 0.0, 0.0, 0.5;
  const Eigen::Isometry3d X = propagate_reference(ref, 0.1);
  EXPECT_TRUE(X.translation().isApprox(Eigen::Vector3d(0.402, -0.1, 0.199), 1e-15));
  const Eigen::Matrix3d R_expected =
      Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      ref.X_base_tool.linear();
  EXPECT_TRUE(X.linear().isApprox(R_expected, 1e-15));
}

TEST(ToolFrameHelpers, SpeedLimitScaleBringsTheFastestJointToItsLimit) {
  Eigen::VectorXd qd(3), limit(3);
  qd << 1.0, -4.0, 2.0;
  limit << 2.0, 2.0, 0.5;
  EXPECT_DOUBLE_EQ(speed_limit_scale(qd, limit), 0.25);  // joint 2: 2 * 0.25 = 0.5
  EXPECT_DOUBLE_EQ(speed_limit_scale(qd * 0.1, limit), 1.0);
}

TEST(ToolFrameHelpers, RefusesStepsIntoOrAcrossTheSingularBand) {
  EXPECT_EQ(singular_step_message(0.05, 0.04, 1e-4), "");
  EXPECT_EQ(singular_step_message(-0.05, -0.04, 1e-4), "");
  EXPECT_EQ(singular_step_message(0.05, 5e-5, 1e-4),
            "at the next command: |det J| = 5.00e-05 below 1e-04");
  // Both ends outside the band, but det J = 0 in between.
  EXPECT_EQ(singular_step_message(2.17e-3, -1.57e-3, 1e-4),
            "det J changes sign from 2.17e-03 to -1.57e-03 at the next command: singular in "
            "between");
}

TEST(ToolFrame, RejectsANonFiniteOffset) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation().x() = std::nan("");
  EXPECT_THROW(ToolFrame{X}, std::invalid_argument);
}

}  // namespace
}  // namespace testbed::controllers
