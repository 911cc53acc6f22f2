#pragma once
// Resolved-rate controller (seed 1, section 4.2, Algorithm 4) for the UR5's tool frame.
//
// Per cycle, with the controller's own joint command q_cmd (the integrator state) and the
// reference for the instant q_cmd stands for (the output is the command one period later):
//   X     = X_base_tool(q_cmd)                            (PoE forward kinematics)
//   |det J_b,flange(q_cmd)| < tol                         -> status singular, hold
//   xi    = log(X^-1 X_des)                               (body error twist, tool frame)
//   V_ff  = Ad(X^-1) [v_des - w_des x p_des; w_des]       (reference velocity, tool frame;
//                                                          = R^T [v_des; w_des] at zero error)
//   J_b   = Ad(X_flange_tool^-1) J_b,flange(q_cmd)        (body Jacobian of the tool frame)
//   qd    = J_b^-1 (K xi + V_ff),  K = diag(K_p I3, K_w I3)   (1/s)
//   qd   *= s = min(1, min_i qd_max_i / |qd_i|)           (seed lines 13-14, direction kept)
//   |det J_b,flange(q_cmd + qd dt)| < tol, or det J changes sign on the step (tool_frame.h)
//                                                         -> status singular, hold
//   q_cmd += qd dt.
// Error dynamics: d/dt xi = -K xi to first order, so an error decays as exp(-K t) (discrete:
// (1 - K dt)^n, stable for K dt < 2). The feed-forward makes tracking exact up to the Euler
// integration error of q_cmd += qd dt (micrometres at 20 mm/s and 125 Hz). The seed's loop ends
// when the error is below a tolerance; as a PoseTracker it simply keeps regulating.
#include <Eigen/Geometry>

#include "controllers/pose_tracker.h"
#include "controllers/tool_frame.h"
#include "controllers/tool_reference.h"
#include "kinematics/robots.h"

namespace testbed::controllers {

struct ResolvedRateParams {
  double position_gain_1_s = 20.0;  // K_p on the linear part of xi, >= 0
  double rotation_gain_1_s = 20.0;  // K_w on the angular part of xi, >= 0
  // On |det J_b,flange| (m^3); see tool_frame.h for why that Jacobian. >= 0 (0
  // leaves only the sign-change check).
  double singularity_tolerance = 1e-4;
  // Per joint, > 0.
  Eigen::VectorXd max_joint_speed_rad_s = kinematics::ur5_spec().max_joint_speed_rad_s;
};

class ResolvedRate : public PoseTracker {
 public:
  // Throws std::invalid_argument naming the parameter when one is out of range.
  ResolvedRate(const Eigen::Isometry3d& X_flange_tool, ResolvedRateParams params = {});

  void reset(const Eigen::VectorXd& q_rad) override;
  TrackerOutput update(const ToolReference& reference, double dt_s) override;
  const char* name() const override { return "resolved_rate"; }

  const Eigen::VectorXd& q_cmd_rad() const { return q_cmd_rad_; }
  const ResolvedRateParams& params() const { return params_; }

 private:
  ToolFrame tool_;
  ResolvedRateParams params_;
  Eigen::VectorXd q_cmd_rad_;
};

}  // namespace testbed::controllers
