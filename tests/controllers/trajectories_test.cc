// Joint moves and tool paths: they start and end where asked, at rest, never above the speed
// limits, and their velocity is the derivative of their position.
#include <gtest/gtest.h>

#include "controllers/cartesian_path.h"
#include "controllers/joint_trajectory.h"

namespace testbed::controllers {
namespace {

TEST(JointTrajectory, EndsAtRestAndStaysUnderTheSpeedLimit) {
  Eigen::VectorXd q0(3), q1(3), limit(3);
  q0 << 0.0, 1.0, -2.0;
  q1 << 1.5, 0.5, -2.0;
  limit << 3.0, 1.0, 3.0;
  const JointTrajectory move(q0, q1, limit, 0.5);
  // Joint 0 needs 15/8 * 1.5 / 1.5 = 1.875 s, joint 1 15/8 * 0.5 / 0.5 = 1.875 s.
  EXPECT_NEAR(move.duration_s(), 1.875, 1e-12);
  EXPECT_EQ(move.at(0.0).q_rad, q0);
  EXPECT_EQ(move.at(move.duration_s()).q_rad, q1);
  EXPECT_EQ(move.at(move.duration_s() + 1.0).qd_rad_s.norm(), 0.0);
  double peak = 0.0;
  for (double t = 0.0; t <= move.duration_s(); t += 1e-3) {
    const auto a = move.at(t), b = move.at(t + 1e-6);
    const Eigen::VectorXd numeric = (b.q_rad - a.q_rad) / 1e-6;
    EXPECT_LT((numeric - a.qd_rad_s).cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_TRUE(((a.qd_rad_s.cwiseAbs().array()) <= 0.5 * limit.array() + 1e-12).all());
    peak = std::max(peak, std::abs(a.qd_rad_s[0]));
  }
  EXPECT_NEAR(peak, 1.5, 1e-3);  // the slowest-allowed joint runs at its allowed peak
}

Eigen::Isometry3d at(double x, double y, double z, double yaw = 0.0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << x, y, z;
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
  return X;
}

TEST(CartesianPath, StopsAtEveryWaypointAndKeepsToStraightLines) {
  const CartesianPath path({{at(0, 0, 0), 0.1, false},
                            {at(0.1, 0, 0), 0.02, true},
                            {at(0.1, 0.05, 0, 0.5), 0.05, false}});
  ASSERT_EQ(path.waypoints().size(), 3u);
  const double t1 = 15.0 / 8.0 * 0.1 / 0.02;
  EXPECT_NEAR(path.duration_s(), t1 + 15.0 / 8.0 * 0.05 / 0.05, 1e-12);
  EXPECT_LT((path.at(t1).X_base_tool.translation() - Eigen::Vector3d(0.1, 0, 0)).norm(), 1e-12);
  EXPECT_LT(path.at(t1).V_base_tool.norm(), 1e-12);
  EXPECT_EQ(path.segment_at(0.5 * t1), 0);
  EXPECT_EQ(path.segment_at(t1 + 0.1), 1);
  EXPECT_EQ(path.segment_at(path.duration_s() + 0.1), -1);
  for (double t = 0.0; t < path.duration_s(); t += 0.01) {
    const ToolReference r = path.at(t);
    const Eigen::Vector3d p = r.X_base_tool.translation();
    if (t < t1) {
      EXPECT_NEAR(p.y(), 0.0, 1e-15);  // first segment on the x axis
    } else {
      EXPECT_NEAR(p.x(), 0.1, 1e-12);  // second parallel to y
    }
    EXPECT_LE(r.V_base_tool.head<3>().norm(), (t < t1 ? 0.02 : 0.05) + 1e-12);
    const Eigen::Vector3d numeric = (path.at(t + 1e-6).X_base_tool.translation() - p) / 1e-6;
    EXPECT_LT((numeric - r.V_base_tool.head<3>()).norm(), 1e-5);
  }
  // Orientation arrives at the last waypoint's yaw.
  const Eigen::AngleAxisd end(path.at(path.duration_s()).X_base_tool.linear());
  EXPECT_NEAR(end.angle(), 0.5, 1e-12);
}

TEST(CartesianPath, RejectsTooFewWaypointsAndZeroSpeeds) {
  EXPECT_THROW(CartesianPath({{at(0, 0, 0), 0.1, false}}), std::invalid_argument);
  EXPECT_THROW(CartesianPath({{at(0, 0, 0), 0.1, false}, {at(1, 0, 0), 0.0, false}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace testbed::controllers
