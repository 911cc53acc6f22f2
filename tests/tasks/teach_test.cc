// The teach-point protocol on the mock arm: freedrive on, the hand moves the arm, Enter records
// the configuration, twice; freedrive off; the clock keeps ticking while it waits.
#include <gtest/gtest.h>

#include <sstream>

#include "hal/mock/mock_backend.h"
#include "kinematics/robots.h"
#include "tasks/teach.h"

namespace testbed::tasks {
namespace {

TEST(Teach, RecordsTwoConfigurationsMovedByHand) {
  const auto r = kinematics::ur5_spec();
  auto m =
      hal::mock::make_mock_rig({r.joint_names, r.q_min_rad, r.q_max_rad, r.max_joint_speed_rad_s},
                               Eigen::VectorXd::Zero(6), 0.008);
  Eigen::VectorXd q_a = Eigen::VectorXd::Constant(6, 0.1), q_b = Eigen::VectorXd::Constant(6, -0.2);
  int polls = 0;
  // The user moves the arm to q_a, presses Enter at poll 50; moves to q_b, Enter at poll 120.
  const auto enter = [&]() {
    ++polls;
    if (polls == 10) m.arm->move_by_hand(q_a);
    if (polls == 80) m.arm->move_by_hand(q_b);
    return polls == 50 || polls == 120;
  };
  std::ostringstream prompt;
  const TeachResult t = teach_two_points(*m.rig, enter, prompt);
  ASSERT_TRUE(t.result) << t.result.message;
  EXPECT_EQ(t.taught.start_q_rad, q_a);
  EXPECT_EQ(t.taught.end_q_rad, q_b);
  EXPECT_FALSE(m.arm->freedrive());
  EXPECT_NEAR(m.clock->time_s(), 120 * 0.008, 1e-9);  // one tick per poll
  EXPECT_NE(prompt.str().find("START point"), std::string::npos);
  EXPECT_NE(prompt.str().find("END point"), std::string::npos);
  // After teaching, commands move the arm again, starting from where the hand left it.
  Eigen::VectorXd q_next = q_b;
  q_next[0] += 0.01;
  EXPECT_TRUE(m.arm->write({q_next, Eigen::VectorXd::Zero(6)}));
}

TEST(Teach, TimesOutWithoutEnter) {
  const auto r = kinematics::ur5_spec();
  auto m =
      hal::mock::make_mock_rig({r.joint_names, r.q_min_rad, r.q_max_rad, r.max_joint_speed_rad_s},
                               Eigen::VectorXd::Zero(6), 0.008);
  std::ostringstream prompt;
  const TeachResult t = teach_two_points(
      *m.rig, [] { return false; }, prompt, 1.0);
  EXPECT_FALSE(t.result);
  EXPECT_NE(t.result.message.find("no Enter within 1 s"), std::string::npos);
  EXPECT_FALSE(m.arm->freedrive());
}

}  // namespace
}  // namespace testbed::tasks
