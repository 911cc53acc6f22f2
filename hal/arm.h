#pragma once
// A position-servoed robot arm, as UR's servoj/RTDE and ABB's EGM present it: it reports joint
// state and the flange pose its controller computes, and takes joint position (+ velocity
// feed-forward) targets once per control period.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "hal/device.h"

namespace testbed::hal {

struct ArmInfo {
  std::vector<std::string> joint_names;
  Eigen::VectorXd q_min_rad, q_max_rad;
  Eigen::VectorXd max_joint_speed_rad_s;
  int dof() const { return static_cast<int>(joint_names.size()); }
};

struct ArmState {
  double t_s = 0.0;
  Eigen::VectorXd q_rad;
  Eigen::VectorXd qd_rad_s;
  Eigen::Isometry3d X_base_tool0 = Eigen::Isometry3d::Identity();  // as the controller reports
};

struct ArmCommand {
  Eigen::VectorXd q_rad;     // position target for the end of this control period
  Eigen::VectorXd qd_rad_s;  // velocity feed-forward (zero to just track positions)
};

class Arm : public Device {
 public:
  using Device::Device;

  virtual const ArmInfo& info() const = 0;
  // The latest state (refreshed by the clock's tick); never blocks.
  virtual Result read(ArmState& out) = 0;
  // Sends the target; refused unless active; bad commands fault the device.
  virtual Result write(const ArmCommand& command) = 0;

  // Freedrive (teach mode): the arm can be moved by hand; position commands are ignored while
  // on. Backends without it refuse (the default).
  virtual bool supports_freedrive() const { return false; }
  virtual Result set_freedrive(bool on) {
    (void)on;
    return Result::error(ErrorKind::refused, name() + ": this backend has no freedrive");
  }

 protected:
  // Shared checks for every backend: sizes, finite values, joint and speed limits. The speed
  // implied by a position target is measured from the previous target (the measured joints
  // on the first command after activation), as the real controller's speed check sees it.
  Result check_command(const ArmCommand& command, const Eigen::VectorXd& q_previous_target_rad,
                       double period_s) const;
};

}  // namespace testbed::hal
