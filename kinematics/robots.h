#pragma once
// Published kinematics of the robots the testbed drives.
#include <string>
#include <vector>

#include "kinematics/dh_chain.h"

namespace testbed::kinematics {

// UR5 (CB3), UR's published standard DH parameters; zero = the controller's zero
// (arm stretched horizontally). Flange = UR's tool0 with zero TCP offset.
DhChain ur5_chain();

// ABB IRB120, standard DH with the offsets that make q = 0 the ABB calibration pose
// (tool0 0.374 m forward and 0.630 m up from base).
DhChain irb120_chain();

// A robot as its manufacturer publishes it: kinematics, joint names, limits.
struct RobotSpec {
  std::string name;
  DhChain chain;
  std::vector<std::string> joint_names;
  Eigen::VectorXd q_min_rad, q_max_rad, max_joint_speed_rad_s;
};

RobotSpec ur5_spec();
RobotSpec irb120_spec();

}  // namespace testbed::kinematics
