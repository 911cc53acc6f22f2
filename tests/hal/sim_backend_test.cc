// The MuJoCo backend through the HAL: time, servo tracking with gravity compensation and
// velocity feed-forward, the pen's contact force against the spring law, command checks.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "controllers/differential_ik.h"
#include "controllers/joint_trajectory.h"
#include "hal/sim/sim_backend.h"
#include "kinematics/robots.h"

namespace testbed::hal::sim {
namespace {

SimCellSpec ur5_spec(double period_s = 0.008) {
  SimCellSpec s;
  s.model_path = std::string(TESTBED_MODELS_DIR) + "/ur5_draw.xml";
  s.arm_joints = kinematics::ur5_spec().joint_names;
  s.tool_force_body = "pen";
  s.control_period_s = period_s;
  return s;
}

struct Ur5 {
  SimBackend backend{ur5_spec()};
  std::unique_ptr<Rig> rig = backend.make_rig();
  Ur5() { EXPECT_TRUE(rig->start()); }
  ArmState state() {
    ArmState s;
    EXPECT_TRUE(rig->arm().read(s));
    return s;
  }
};

TEST(SimBackend, ATickIsOneControlPeriodOfPhysics) {
  Ur5 u;
  // 8 ms over the model's own <option timestep>.
  const auto m = testbed::sim::load_model(std::string(TESTBED_MODELS_DIR) + "/ur5_draw.xml");
  EXPECT_EQ(u.backend.substeps_per_tick(), std::lround(0.008 / m->opt.timestep));
  EXPECT_EQ(u.backend.substeps_per_tick(), 8);  // 8 ms / 1 ms
  for (int i = 1; i <= 10; ++i) {
    ASSERT_TRUE(u.rig->clock().wait_for_tick());
    EXPECT_NEAR(u.rig->clock().time_s(), 0.008 * i, 1e-12);
  }
}

TEST(SimBackend, ControlPeriodMustBeAWholeNumberOfPhysicsSteps) {
  EXPECT_THROW(SimBackend(ur5_spec(0.0007)), testbed::sim::SimError);
}

TEST(SimBackend, ReportedFlangePoseIsTheDhForwardKinematics) {
  Ur5 u;
  const ArmState s = u.state();
  const Eigen::Isometry3d X_dh = kinematics::ur5_chain().flange_pose(s.q_rad);
  EXPECT_LT((X_dh.translation() - s.X_base_tool0.translation()).norm(), 1e-9);
  EXPECT_LT(Eigen::AngleAxisd(X_dh.linear().transpose() * s.X_base_tool0.linear()).angle(), 1e-9);
}

TEST(SimBackend, HoldsItsPoseAgainstGravity) {
  Ur5 u;
  const Eigen::VectorXd q0 = u.state().q_rad;
  for (int i = 0; i < 125; ++i) {  // 1 s
    ASSERT_TRUE(u.rig->arm().write({q0, Eigen::VectorXd::Zero(6)}));
    ASSERT_TRUE(u.rig->clock().wait_for_tick());
  }
  // Without gravity compensation the shoulder would sag by ~tau_g / kp = 50 N m / 2e4 = 2.5 mrad.
  EXPECT_LT((u.state().q_rad - q0).cwiseAbs().maxCoeff(), 2e-5);
}

// Joint-space tracking error of a quintic move, with or without velocity feed-forward.
double tracking_error_rad(bool feed_forward) {
  Ur5 u;
  const Eigen::VectorXd q0 = u.state().q_rad;
  Eigen::VectorXd q1 = q0;
  q1[0] += 0.5;
  q1[1] -= 0.3;
  q1[5] += 1.0;
  const controllers::JointTrajectory move(q0, q1, kinematics::ur5_spec().max_joint_speed_rad_s,
                                          0.5);
  double worst = 0.0;
  for (double t = 0.0; t < move.duration_s() + 0.5; t += 0.008) {
    const auto sp = move.at(t + 0.008);
    EXPECT_TRUE(
        u.rig->arm().write({sp.q_rad, feed_forward ? sp.qd_rad_s : Eigen::VectorXd::Zero(6)}));
    EXPECT_TRUE(u.rig->clock().wait_for_tick());
    worst = std::max(worst, (u.state().q_rad - move.at(t + 0.008).q_rad).cwiseAbs().maxCoeff());
    if (getenv("DBG"))
      std::cerr << t << " " << (u.state().q_rad - move.at(t + 0.008).q_rad).transpose() << "\n";
  }
  EXPECT_LT((u.state().q_rad - q1).cwiseAbs().maxCoeff(), 1e-4);
  return worst;
}

TEST(SimBackend, VelocityFeedForwardCutsTheServoLag) {
  const double with_ff = tracking_error_rad(true);
  const double without_ff = tracking_error_rad(false);
  RecordProperty("with_ff_rad", std::to_string(with_ff));
  EXPECT_LT(with_ff, 2e-3);
  EXPECT_LT(with_ff, 0.5 * without_ff);
}

TEST(SimBackend, PenForceThroughTheHalFollowsTheSpringLaw) {
  Ur5 u;
  const auto robot = kinematics::ur5_spec();
  Eigen::Isometry3d X_tool0_tip = Eigen::Isometry3d::Identity();
  X_tool0_tip.translation() = Eigen::Vector3d(0, 0, 0.12);
  // Rest tip 2 mm below the paper top (z = 0.002 m in the base frame), pen vertical.
  const ArmState s0 = u.state();
  controllers::ToolReference target;
  target.X_base_tool = robot.chain.tool_pose(s0.q_rad, X_tool0_tip);
  target.X_base_tool.translation().z() = 0.0;
  controllers::DifferentialIk ik(robot.chain, X_tool0_tip,
                                 {5.0, 5.0, 1e-3, robot.max_joint_speed_rad_s * 0.2});
  ik.reset(s0.q_rad);
  for (int i = 0; i < 500; ++i) {  // 4 s: converges exponentially at 5 1/s
    const auto out = ik.update(target, 0.008);
    ASSERT_TRUE(u.rig->arm().write({out.q_cmd_rad, out.qd_cmd_rad_s}));
    ASSERT_TRUE(u.rig->clock().wait_for_tick());
  }
  for (int i = 0; i < 125; ++i) ASSERT_TRUE(u.rig->clock().wait_for_tick());  // settle 1 s

  ForceReading f;
  ASSERT_TRUE(u.rig->tool_force().read(f));
  const auto& world = u.backend.world();
  const double q_pen = world.data()->qpos[world.joint_qpos_address("pen_slide")];
  const double k = 500.0, preload = 1.0, m_pen = 0.015, g = 9.81;
  EXPECT_NEAR(q_pen, 0.002, 1e-4);  // the paper sinks by tens of micrometres only
  EXPECT_NEAR(f.force_N.z(), k * q_pen + preload + m_pen * g, 0.01 * f.force_N.z());
}

TEST(SimBackend, AJumpInTheTargetFaultsTheArmAndItHolds) {
  Ur5 u;
  const Eigen::VectorXd q0 = u.state().q_rad;
  Eigen::VectorXd jump = q0;
  jump[2] += 0.1;  // 12.5 rad/s in one period
  const Result r = u.rig->arm().write({jump, Eigen::VectorXd::Zero(6)});
  EXPECT_EQ(r.kind, ErrorKind::bad_command);
  EXPECT_EQ(u.rig->arm().state(), LifecycleState::fault);
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(u.rig->clock().wait_for_tick());
  EXPECT_LT((u.state().q_rad - q0).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(SimBackend, ToolForceIsZeroInTheAir) {
  Ur5 u;
  ASSERT_TRUE(u.rig->clock().wait_for_tick());
  ForceReading f;
  ASSERT_TRUE(u.rig->tool_force().read(f));
  EXPECT_EQ(f.force_N.z(), 0.0);
}

}  // namespace
}  // namespace testbed::hal::sim
