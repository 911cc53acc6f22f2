#include "kinematics/manipulability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "kinematics/poe_chain.h"
#include "kinematics/robots.h"
#include "tests/kinematics/test_util.h"

namespace testbed::kinematics {
namespace {

using test::report;

constexpr double kPi = std::numbers::pi;

// UR's usual "home": upper arm up, forearm forward, tool pointing down (well conditioned).
Eigen::VectorXd ur5_home_q() {
  Eigen::VectorXd q(6);
  q << 0.0, -kPi / 2.0, kPi / 2.0, -kPi / 2.0, -kPi / 2.0, 0.0;
  return q;
}

TEST(Manipulability, PositiveAtHome) {
  const DhChain dh = ur5_chain();
  const auto J = dh.tool_jacobian(ur5_home_q(), Eigen::Isometry3d::Identity());
  const double w = yoshikawa_manipulability(J);
  report("Yoshikawa at home", w);
  report("smallest singular value at home", smallest_singular_value(J));
  EXPECT_GT(w, 1e-3);
  EXPECT_GT(smallest_singular_value(J), 1e-2);
  EXPECT_NEAR(std::abs(jacobian_determinant(J)), w, 1e-12);  // square J: sqrt(det J J^T) = |det J|
}

TEST(Manipulability, ZeroAtElbowWristAndShoulderSingularities) {
  const DhChain dh = ur5_chain();
  Eigen::VectorXd elbow = ur5_home_q(), wrist = ur5_home_q(), zero = Eigen::VectorXd::Zero(6);
  elbow[2] = 0.0;  // upper arm and forearm aligned
  wrist[4] = 0.0;  // axes 4 and 6 parallel
  // q = 0 is both elbow-stretched and wrist-singular (theta5 = 0).
  for (const Eigen::VectorXd& q : {elbow, wrist, zero}) {
    const auto J = dh.tool_jacobian(q, Eigen::Isometry3d::Identity());
    EXPECT_LT(yoshikawa_manipulability(J), 1e-12);
    EXPECT_LT(std::abs(jacobian_determinant(J)), 1e-12);
    EXPECT_LT(smallest_singular_value(J), 1e-12);
  }
  report("Yoshikawa at theta3 = 0",
         yoshikawa_manipulability(dh.tool_jacobian(elbow, Eigen::Isometry3d::Identity())));
  report("Yoshikawa at theta5 = 0",
         yoshikawa_manipulability(dh.tool_jacobian(wrist, Eigen::Isometry3d::Identity())));
}

TEST(Manipulability, DeterminantIsTheSameForSpatialBodyAndGeometricJacobians) {
  std::mt19937 rng(31);
  const PoeChain poe = ur5_poe();
  const DhChain dh = ur5_chain();
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = test::random_ur5_q(rng);
    const double det_s = jacobian_determinant(poe.spatial_jacobian(q));
    EXPECT_NEAR(jacobian_determinant(poe.body_jacobian(q)), det_s, 1e-13);
    EXPECT_NEAR(jacobian_determinant(dh.tool_jacobian(q, Eigen::Isometry3d::Identity())), det_s,
                1e-13);
  }
}

TEST(Manipulability, NonSquareJacobians) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, 5);
  J.topLeftCorner<5, 5>().setIdentity();
  EXPECT_THROW(jacobian_determinant(J), std::invalid_argument);
  EXPECT_EQ(yoshikawa_manipulability(J), 0.0);  // 6 x 5: J J^T is rank deficient
  Eigen::MatrixXd wide = Eigen::MatrixXd::Zero(3, 4);
  wide(0, 0) = 2.0;
  wide(1, 1) = 3.0;
  wide(2, 3) = 0.5;
  EXPECT_NEAR(yoshikawa_manipulability(wide), std::sqrt((wide * wide.transpose()).determinant()),
              1e-14);
  EXPECT_NEAR(smallest_singular_value(wide), 0.5, 1e-15);
}

}  // namespace
}  // namespace testbed::kinematics
