#pragma once
// Differential inverse kinematics: tracks a tool pose trajectory with joint position and
// velocity commands (the interface of a position-servoed arm such as UR servoj or ABB EGM).
//
// Per cycle, with the commanded joints q_cmd (the controller's own integrator state, so the
// reference is exact kinematically and the servo only has to track it), and the reference for
// the instant q_cmd stands for (the output is the command one period later):
//   e   = [p_des - p(q_cmd); log(R_des R(q_cmd)^T)]          (base frame, m and rad)
//   v   = V_des + K e                                          (feed-forward + feedback)
//   qd  = J^T (J J^T + lambda^2 I)^-1 v                        (damped least squares)
//   qd *= min(1, min_i qd_max_i / |qd_i|)                      (never above the speed limits)
//   q_cmd += qd dt
// Pure computation: no clock, no I/O.
#include <Eigen/Geometry>

#include "controllers/pose_tracker.h"
#include "controllers/tool_reference.h"
#include "kinematics/dh_chain.h"

namespace testbed::controllers {

struct DifferentialIkParams {
  double position_gain_1_s = 20.0;        // K for the positional error
  double rotation_gain_1_s = 20.0;        // K for the rotational error
  double damping = 1e-3;                  // lambda of the damped least squares (m)
  Eigen::VectorXd max_joint_speed_rad_s;  // per joint, > 0
};

struct DifferentialIkState {
  Eigen::VectorXd q_cmd_rad;  // the integrated joint reference
  bool initialised = false;
};

struct DifferentialIkOutput {
  Eigen::VectorXd q_cmd_rad;
  Eigen::VectorXd qd_cmd_rad_s;
  double position_error_m = 0.0;    // |p_des - p(q_cmd)| before this update
  double rotation_error_rad = 0.0;  // angle of R_des R(q_cmd)^T before this update
  double speed_scale = 1.0;         // < 1 when the speed limits clipped the step
};

class DifferentialIk : public PoseTracker {
 public:
  DifferentialIk(kinematics::DhChain chain, const Eigen::Isometry3d& X_flange_tool,
                 DifferentialIkParams params);

  // Starts the integrator at the measured joints.
  void reset(const Eigen::VectorXd& q_rad) override;
  TrackerOutput update(const ToolReference& reference, double dt_s) override;
  const char* name() const override { return "differential_ik"; }

  const DifferentialIkState& state() const { return state_; }
  const DifferentialIkParams& params() const { return params_; }

 private:
  kinematics::DhChain chain_;
  Eigen::Isometry3d X_flange_tool_;
  DifferentialIkParams params_;
  DifferentialIkState state_;
};

}  // namespace testbed::controllers
