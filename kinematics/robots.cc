#include "kinematics/robots.h"

#include <numbers>

namespace testbed::kinematics {

DhChain ur5_chain() {
  constexpr double kHalfPi = std::numbers::pi / 2.0;
  return DhChain({{0.089159, 0.0, kHalfPi, 0.0},
                  {0.0, -0.425, 0.0, 0.0},
                  {0.0, -0.39225, 0.0, 0.0},
                  {0.10915, 0.0, kHalfPi, 0.0},
                  {0.09465, 0.0, -kHalfPi, 0.0},
                  {0.0823, 0.0, 0.0, 0.0}});
}

DhChain irb120_chain() {
  constexpr double kHalfPi = std::numbers::pi / 2.0;
  return DhChain({{0.290, 0.0, -kHalfPi, 0.0},
                  {0.0, 0.270, 0.0, -kHalfPi},
                  {0.0, 0.070, -kHalfPi, 0.0},
                  {0.302, 0.0, kHalfPi, 0.0},
                  {0.0, 0.0, -kHalfPi, 0.0},
                  {0.072, 0.0, 0.0, 0.0}});
}

RobotSpec ur5_spec() {
  constexpr double kPi = std::numbers::pi;
  Eigen::VectorXd q_max(6);
  q_max << 2 * kPi, 2 * kPi, kPi, 2 * kPi, 2 * kPi, 2 * kPi;  // elbow blocked beyond about pi
  return {"ur5",
          ur5_chain(),
          {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
           "wrist_2_joint", "wrist_3_joint"},
          -q_max,
          q_max,
          Eigen::VectorXd::Constant(6, kPi)};
}

RobotSpec irb120_spec() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  Eigen::VectorXd q_min(6), q_max(6), speed(6);
  q_min << -165, -110, -110, -160, -120, -400;
  q_max << 165, 110, 70, 160, 120, 400;
  speed << 250, 250, 250, 320, 320, 420;
  return {"irb120",
          irb120_chain(),
          {"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"},
          q_min * kDeg,
          q_max * kDeg,
          speed * kDeg};
}

}  // namespace testbed::kinematics
