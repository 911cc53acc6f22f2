// The HAL lifecycle: commands are refused unless active; errors fault the device.
#include <gtest/gtest.h>

#include "hal/mock/mock_backend.h"
#include "kinematics/robots.h"

namespace testbed::hal {
namespace {

ArmInfo ur5_info() {
  const auto r = kinematics::ur5_spec();
  return {r.joint_names, r.q_min_rad, r.q_max_rad, r.max_joint_speed_rad_s};
}

TEST(Lifecycle, CommandsAreRefusedUnlessActive) {
  auto m = mock::make_mock_rig(ur5_info(), Eigen::VectorXd::Zero(6), 0.008);
  const ArmCommand hold{Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6)};
  EXPECT_EQ(m.arm->state(), LifecycleState::unconfigured);
  EXPECT_EQ(m.arm->write(hold).kind, ErrorKind::refused);
  ArmState s;
  EXPECT_EQ(m.arm->read(s).kind, ErrorKind::refused);  // nothing to read before configure
  ASSERT_TRUE(m.arm->configure());
  EXPECT_EQ(m.arm->state(), LifecycleState::inactive);
  EXPECT_TRUE(m.arm->read(s));
  EXPECT_EQ(m.arm->write(hold).kind, ErrorKind::refused);
  EXPECT_EQ(m.arm->configure().kind, ErrorKind::refused);  // twice is an error
  ASSERT_TRUE(m.arm->activate());
  EXPECT_TRUE(m.arm->write(hold));
  EXPECT_EQ(m.arm->activate().kind, ErrorKind::refused);
  ASSERT_TRUE(m.arm->deactivate());
  EXPECT_EQ(m.arm->state(), LifecycleState::inactive);
  EXPECT_EQ(m.arm->write(hold).kind, ErrorKind::refused);
}

TEST(Lifecycle, ABadCommandFaultsTheArmUntilDeactivated) {
  auto m = mock::make_mock_rig(ur5_info(), Eigen::VectorXd::Zero(6), 0.008);
  ASSERT_TRUE(m.rig->start());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[2] = 4.0;  // elbow beyond +pi
  const Result r = m.arm->write({q, Eigen::VectorXd::Zero(6)});
  EXPECT_EQ(r.kind, ErrorKind::bad_command);
  EXPECT_NE(r.message.find("elbow_joint target 4.0000 rad outside"), std::string::npos)
      << r.message;
  EXPECT_EQ(m.arm->state(), LifecycleState::fault);
  EXPECT_EQ(m.arm->write({Eigen::VectorXd::Zero(6), {}}).kind, ErrorKind::refused);
  EXPECT_TRUE(m.rig->stop());
  EXPECT_EQ(m.arm->state(), LifecycleState::inactive);
  EXPECT_TRUE(m.arm->activate());  // recoverable after a stop, like a protective stop
}

TEST(Lifecycle, RigStartBringsEveryDeviceUpAndStopBringsThemDown) {
  auto m = mock::make_mock_rig(ur5_info(), Eigen::VectorXd::Zero(6), 0.008);
  ASSERT_TRUE(m.rig->start());
  EXPECT_EQ(m.arm->state(), LifecycleState::active);
  EXPECT_EQ(m.tool_force->state(), LifecycleState::active);
  ASSERT_TRUE(m.rig->stop());
  EXPECT_EQ(m.arm->state(), LifecycleState::inactive);
  EXPECT_EQ(m.tool_force->state(), LifecycleState::inactive);
  EXPECT_EQ(m.arm->commands_received(), 1);  // the hold command of the safe stop
}

}  // namespace
}  // namespace testbed::hal
