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
// Pass-through waypoints: one rest-to-rest move over the polyline. Velocity is the numeric
// derivative of position everywhere, speed and acceleration stay within the limits, and the
// move only comes to rest at the ends.
void expect_consistent(const CartesianPath& path, double max_speed, double max_accel,
                       bool reaches_speed = true) {
  double peak_speed = 0.0, peak_accel = 0.0, prev_speed = 0.0;
  const double dt = 1e-4;
  for (double t = 0.0; t < path.duration_s(); t += dt) {
    const ToolReference a = path.at(t), b = path.at(t + 1e-7);
    const Eigen::Vector3d numeric =
        (b.X_base_tool.translation() - a.X_base_tool.translation()) / 1e-7;
    EXPECT_LT((numeric - a.V_base_tool.head<3>()).norm(), 1e-4) << "t=" << t;
    const double speed = a.V_base_tool.head<3>().norm();
    peak_speed = std::max(peak_speed, speed);
    // Speed changes (tangential acceleration); direction changes at the corners are the blend.
    if (t > 0.0) peak_accel = std::max(peak_accel, std::abs(speed - prev_speed) / dt);
    prev_speed = speed;
  }
  EXPECT_LE(peak_speed, max_speed * (1 + 1e-9));
  EXPECT_LE(peak_accel, max_accel * 1.01);
  if (reaches_speed) {
    EXPECT_GT(peak_speed, 0.9 * max_speed);
  }
}

TEST(CartesianPath, PassThroughWaypointsMakeOneQuinticMove) {
  const CartesianPath path({{at(0, 0, 0), 0.1, false},
                            {at(0.1, 0, 0), 0.1, true, true},
                            {at(0.1, 0.1, 0), 0.1, true, true},
                            {at(0.2, 0.1, 0), 0.1, true}});
  EXPECT_EQ(path.run_count(), 1);
  // One quintic over 0.3 m at 0.1 m/s peak: 15/8 * 3 s.
  EXPECT_NEAR(path.duration_s(), 15.0 / 8.0 * 3.0, 1e-12);
  // Halfway in time is halfway along the polyline: the middle of the second segment.
  EXPECT_LT(
      (path.at(path.duration_s() / 2).X_base_tool.translation() - Eigen::Vector3d(0.1, 0.05, 0))
          .norm(),
      1e-12);
  // Crossing the corner at speed (not at rest).
  const double t_corner = path.duration_s() * 0.3;  // before the first corner, moving
  EXPECT_GT(path.at(t_corner).V_base_tool.head<3>().norm(), 0.05);
  expect_consistent(path, 0.1, 1e9);
  EXPECT_EQ(path.segment_at(0.0), 0);
  EXPECT_EQ(path.segment_at(path.duration_s() / 2), 1);
  EXPECT_EQ(path.segment_at(path.duration_s() + 1), -1);
}

TEST(CartesianPath, CruisingRunsTakeLengthOverSpeedPlusOneRamp) {
  PathLimits limits;
  limits.max_acceleration_m_s2 = 0.5;
  limits.cruise = true;
  std::vector<PathWaypoint> wp = {{at(0, 0, 0), 0.05, false}};
  for (int i = 1; i <= 20; ++i) wp.push_back({at(0.01 * i, 0.002 * (i % 2), 0), 0.05, true, true});
  wp.back().pass_through = false;
  double length = 0.0;
  for (size_t i = 1; i < wp.size(); ++i) {
    length += (wp[i].X_base_tool.translation() - wp[i - 1].X_base_tool.translation()).norm();
  }
  const CartesianPath path(wp, limits);
  const double ramp_s = 15.0 / 8.0 * 0.05 / 0.5;
  EXPECT_NEAR(path.duration_s(), length / 0.05 + ramp_s, 1e-12);
  expect_consistent(path, 0.05, 0.5);
  EXPECT_LT(
      (path.at(path.duration_s()).X_base_tool.translation() - wp.back().X_base_tool.translation())
          .norm(),
      1e-15);
  // A short run cannot reach the speed: one quintic within the acceleration limit.
  const CartesianPath short_path({{at(0, 0, 0), 0.05, false},
                                  {at(0.001, 0, 0), 0.05, true, true},
                                  {at(0.002, 0, 0), 0.05, true}},
                                 limits);
  EXPECT_NEAR(short_path.duration_s(), std::sqrt(10.0 / std::sqrt(3.0) * 0.002 / 0.5), 1e-12);
  expect_consistent(short_path, 0.05, 0.5, false);
}

}  // namespace testbed::controllers
