// The control program's register protocol as the virtual controller executes it, against hand
// computation: servoj reaches its target in its time along a straight joint-space line, speed
// scaling slows it, speedj ramps at its acceleration, and the watchdog stops the arm after the
// program's time without a new counter.
#include <gtest/gtest.h>

#include "virtual/ur/motion_interpreter.h"

namespace testbed::virtual_peer::ur {
namespace {

namespace urs = protocols::urscript;

ProgramRegisters servoj(const Eigen::VectorXd& q, double t, int counter) {
  ProgramRegisters r;
  r.command = static_cast<int>(urs::Command::servoj);
  r.watchdog_counter = counter;
  for (int i = 0; i < 6; ++i) r.args[i] = q[i];
  r.args[6] = t;
  r.args[7] = 0.1;
  r.args[8] = 300;
  return r;
}

TEST(MotionInterpreter, ServojInterpolatesToTheTargetOverItsTime) {
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(6);
  MotionInterpreter m({0.1, 4.0}, q0, 0.002);
  Eigen::VectorXd target = Eigen::VectorXd::Constant(6, 0.008);
  InterpreterOutput out;
  for (int k = 1; k <= 4; ++k) {  // 8 ms at 2 ms cycles
    out = m.step(servoj(target, 0.008, k), 1.0, q0);
    EXPECT_NEAR(out.q_set_rad[0], 0.002 * k, 1e-12) << k;
    EXPECT_NEAR(out.qd_set_rad_s[0], 1.0, 1e-9);  // 0.008 rad in 8 ms
  }
  out = m.step(servoj(target, 0.008, 5), 1.0, q0);  // reached: holds
  EXPECT_NEAR(out.q_set_rad[0], 0.008, 1e-12);
  EXPECT_NEAR(out.qd_set_rad_s[0], 0.0, 1e-12);
}

TEST(MotionInterpreter, SpeedScalingStretchesTheControllersTime) {
  MotionInterpreter m({0.1, 4.0}, Eigen::VectorXd::Zero(6), 0.002);
  const Eigen::VectorXd target = Eigen::VectorXd::Constant(6, 0.008);
  InterpreterOutput out;
  for (int k = 1; k <= 4; ++k) out = m.step(servoj(target, 0.008, k), 0.5, target);
  EXPECT_NEAR(out.q_set_rad[0], 0.004, 1e-12);  // half way at half speed
}

TEST(MotionInterpreter, SpeedjRampsAtItsAcceleration) {
  MotionInterpreter m({0.1, 4.0}, Eigen::VectorXd::Zero(6), 0.002);
  ProgramRegisters r;
  r.command = static_cast<int>(urs::Command::speedj);
  r.args[0] = 1.0;   // rad/s on joint 0
  r.args[6] = 10.0;  // rad/s^2: 0.02 rad/s per cycle
  InterpreterOutput out;
  for (int k = 1; k <= 10; ++k) {
    r.watchdog_counter = k;
    out = m.step(r, 1.0, Eigen::VectorXd::Zero(6));
  }
  EXPECT_NEAR(out.qd_set_rad_s[0], 0.2, 1e-12);
  EXPECT_NEAR(out.qd_set_rad_s[1], 0.0, 1e-12);
}

TEST(MotionInterpreter, WatchdogStopsTheArmWhenTheCounterStops) {
  MotionInterpreter m({0.02, 4.0}, Eigen::VectorXd::Zero(6), 0.002);
  ProgramRegisters r;
  r.command = static_cast<int>(urs::Command::speedj);
  r.args[0] = 0.2;
  r.args[6] = 100.0;
  for (int k = 1; k <= 20; ++k) {
    r.watchdog_counter = k;
    m.step(r, 1.0, Eigen::VectorXd::Zero(6));
  }
  // The counter stays at 20: 9 quiet cycles (0.018 s) are allowed; once the quiet time passes
  // 0.02 s (the 10th or 11th cycle, as the script's sum of step times rounds) the arm stops.
  InterpreterOutput out;
  for (int k = 0; k < 9; ++k) out = m.step(r, 1.0, Eigen::VectorXd::Zero(6));
  EXPECT_EQ(out.status, urs::Status::ready);
  for (int k = 0; k < 2; ++k) out = m.step(r, 1.0, Eigen::VectorXd::Zero(6));
  EXPECT_EQ(out.status, urs::Status::watchdog);
  EXPECT_TRUE(m.finished());
  // stopj at 4 rad/s^2 from 0.2 rad/s: zero after 0.05 s (25 cycles), and it stays stopped.
  for (int k = 0; k < 30; ++k) out = m.step(r, 1.0, Eigen::VectorXd::Zero(6));
  EXPECT_NEAR(out.qd_set_rad_s[0], 0.0, 1e-12);
}

TEST(MotionInterpreter, ServojArgumentsOutOfTheRobotsRangeAreAFault) {
  MotionInterpreter m({0.1, 4.0}, Eigen::VectorXd::Zero(6), 0.002);
  ProgramRegisters r = servoj(Eigen::VectorXd::Zero(6), 0.008, 1);
  r.args[7] = 0.5;  // lookahead above 0.2 s
  EXPECT_TRUE(m.step(r, 1.0, Eigen::VectorXd::Zero(6)).error.has_value());
}

TEST(ControlProgram, CarriesItsOptionsInItsHeaderAndIsRecognised) {
  const std::string script = urs::control_program({0.25, 3.0});
  ASSERT_EQ(script.rfind(std::string(urs::kHeader), 0), 0u);
  const auto parsed = urs::parse_control_program(script);
  ASSERT_TRUE(parsed.has_value());
  EXPECT_DOUBLE_EQ(parsed->watchdog_s, 0.25);
  EXPECT_DOUBLE_EQ(parsed->stop_acceleration_rad_s2, 3.0);
  EXPECT_NE(script.find("servoj(q, 0, 0, read_input_float_register(30)"), std::string::npos);
  EXPECT_FALSE(urs::parse_control_program("def prog():\nend\n").has_value());
}

}  // namespace
}  // namespace testbed::virtual_peer::ur
