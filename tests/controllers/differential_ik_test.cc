// Differential IK on the UR5: converges to a pose, tracks a straight line exactly (kinematically),
// and never commands a joint above its speed limit.
#include <gtest/gtest.h>

#include "controllers/cartesian_path.h"
#include "controllers/differential_ik.h"
#include "kinematics/robots.h"
#include "tests/ur5_draw_home.h"

namespace testbed::controllers {
namespace {

Eigen::VectorXd home() { return test_data::ur5_draw_home_q_rad(); }

Eigen::Isometry3d pen_offset() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 0, 0, 0.12;
  return X;
}

DifferentialIk make_ik(double gain, double speed_fraction = 1.0) {
  const auto robot = kinematics::ur5_spec();
  return DifferentialIk(robot.chain, pen_offset(),
                        {gain, gain, 1e-3, robot.max_joint_speed_rad_s * speed_fraction});
}

TEST(DifferentialIk, ConvergesToAReachablePose) {
  DifferentialIk ik = make_ik(20.0);
  ik.reset(home());
  const auto chain = kinematics::ur5_chain();
  ToolReference target;
  target.X_base_tool = chain.tool_pose(home(), pen_offset());
  target.X_base_tool.translation() += Eigen::Vector3d(0.03, -0.04, -0.02);
  target.X_base_tool.rotate(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()));
  for (int i = 0; i < 250; ++i) ik.update(target, 0.008);  // 2 s at 20 1/s: e^-40
  const Eigen::Isometry3d X = chain.tool_pose(ik.state().q_cmd_rad, pen_offset());
  EXPECT_LT((X.translation() - target.X_base_tool.translation()).norm(), 1e-9);
  EXPECT_LT(Eigen::AngleAxisd(X.linear().transpose() * target.X_base_tool.linear()).angle(), 1e-9);
}

TEST(DifferentialIk, TracksAStraightLineWithFeedForward) {
  DifferentialIk ik = make_ik(20.0);
  ik.reset(home());
  const auto chain = kinematics::ur5_chain();
  const Eigen::Isometry3d X0 = chain.tool_pose(home(), pen_offset());
  Eigen::Isometry3d X1 = X0;
  X1.translation() += Eigen::Vector3d(0.05, 0.0, 0.0);
  const CartesianPath line({{X0, 0.02, false}, {X1, 0.02, true}});
  double worst_m = 0.0;
  for (double t = 0.0; t < line.duration_s(); t += 0.008) {
    // The reference at the time of the current command; the output is the command for t + dt.
    const auto out = ik.update(line.at(t), 0.008);
    const Eigen::Vector3d p = chain.tool_pose(out.q_cmd_rad, pen_offset()).translation();
    worst_m = std::max(worst_m, (p - line.at(t + 0.008).X_base_tool.translation()).norm());
  }
  // Feed-forward does the work; feedback only mops up the first-order (Euler) integration error
  // of q_cmd += qd dt along the curved joint path: a few micrometres at 20 mm/s and 125 Hz.
  EXPECT_LT(worst_m, 5e-6);
}

TEST(DifferentialIk, NeverExceedsTheJointSpeedLimits) {
  DifferentialIk ik = make_ik(500.0, 0.1);  // an aggressive gain against 0.1 pi rad/s limits
  ik.reset(home());
  ToolReference far;
  far.X_base_tool = kinematics::ur5_chain().tool_pose(home(), pen_offset());
  far.X_base_tool.translation() += Eigen::Vector3d(0.0, 0.2, 0.1);
  bool clipped = false;
  for (int i = 0; i < 100; ++i) {
    const auto out = ik.update(far, 0.008);
    EXPECT_LE(out.qd_cmd_rad_s.cwiseAbs().maxCoeff(), 0.1 * M_PI + 1e-12);
    clipped = clipped || out.speed_scale < 1.0;
  }
  EXPECT_TRUE(clipped);
}

TEST(DifferentialIk, RejectsBadParameters) {
  const auto robot = kinematics::ur5_spec();
  EXPECT_THROW(
      DifferentialIk(robot.chain, pen_offset(), {-1.0, 1.0, 1e-3, robot.max_joint_speed_rad_s}),
      std::invalid_argument);
  EXPECT_THROW(
      DifferentialIk(robot.chain, pen_offset(), {1.0, 1.0, 1e-3, Eigen::VectorXd::Ones(5)}),
      std::invalid_argument);
  DifferentialIk ik = make_ik(1.0);
  EXPECT_THROW(ik.update({}, 0.008), std::logic_error);  // before reset()
}

}  // namespace
}  // namespace testbed::controllers
