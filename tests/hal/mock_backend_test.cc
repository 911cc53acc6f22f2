// The mock backend: a perfect servo, time in whole periods, the same command checks as hardware.
#include <gtest/gtest.h>

#include "hal/mock/mock_backend.h"
#include "kinematics/robots.h"

namespace testbed::hal {
namespace {

mock::MockRig ur5_mock() {
  const auto r = kinematics::ur5_spec();
  return mock::make_mock_rig({r.joint_names, r.q_min_rad, r.q_max_rad, r.max_joint_speed_rad_s},
                             Eigen::VectorXd::Zero(6), 0.008);
}

TEST(MockBackend, CommandBecomesStateAfterOneTick) {
  auto m = ur5_mock();
  ASSERT_TRUE(m.rig->start());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[0] = 0.01;  // 1.25 rad/s over one 8 ms period: within pi rad/s
  ASSERT_TRUE(m.arm->write({q, Eigen::VectorXd::Zero(6)}));
  ArmState s;
  m.arm->read(s);
  EXPECT_EQ(s.q_rad[0], 0.0);
  ASSERT_TRUE(m.clock->wait_for_tick());
  m.arm->read(s);
  EXPECT_EQ(s.q_rad[0], 0.01);
  EXPECT_NEAR(s.qd_rad_s[0], 0.01 / 0.008, 1e-12);
  EXPECT_DOUBLE_EQ(s.t_s, 0.008);
  EXPECT_DOUBLE_EQ(m.clock->time_s(), 0.008);
}

TEST(MockBackend, SpeedOverTheLimitIsRefused) {
  auto m = ur5_mock();
  ASSERT_TRUE(m.rig->start());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[1] = 0.03;  // 3.75 rad/s in one period: over pi rad/s
  const Result r = m.arm->write({q, Eigen::VectorXd::Zero(6)});
  EXPECT_EQ(r.kind, ErrorKind::bad_command);
  EXPECT_NE(r.message.find("shoulder_lift_joint speed 3.750 rad/s over the limit 3.142"),
            std::string::npos)
      << r.message;
}

TEST(MockBackend, NonFiniteAndWrongSizeCommandsAreRefused) {
  auto m = ur5_mock();
  ASSERT_TRUE(m.rig->start());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[3] = std::nan("");
  EXPECT_EQ(m.arm->write({q, {}}).kind, ErrorKind::bad_command);
  m.rig->stop();
  ASSERT_TRUE(m.arm->activate());
  EXPECT_EQ(m.arm->write({Eigen::VectorXd::Zero(5), {}}).kind, ErrorKind::bad_command);
}

TEST(MockBackend, ForceSensorReportsWhatTheTestSets) {
  auto m = ur5_mock();
  ASSERT_TRUE(m.rig->start());
  m.tool_force->set_force({0, 0, 3.5});
  ForceReading f;
  ASSERT_TRUE(m.tool_force->read(f));
  EXPECT_EQ(f.force_N.z(), 3.5);
  EXPECT_EQ(m.tool_force->info().frame, "tool0");
}

}  // namespace
}  // namespace testbed::hal
