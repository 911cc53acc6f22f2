#pragma once
// Jacobian-transpose controller (seed 1, section 4.3, Algorithm 5) for the UR5's tool frame.
//
// Per cycle, with the controller's own joint command q_cmd (the integrator state) and the
// reference for the instant q_cmd stands for (the output is the command one period later):
//   X     = X_base_tool(q_cmd);  |det J_b,flange(q_cmd)| < tol -> status singular, hold
//   xi    = log(X^-1 X_des)                          (body error twist, tool frame, [m; rad])
//   J_b   = Ad(X_flange_tool^-1) J_b,flange(q_cmd)   (body Jacobian of the tool frame)
//   qd    = J_b^T K_jt xi,  K_jt = diag(K_p I3, K_w I3)     (the seed's pure transpose)
//         [+ J_b^-1 V_ff if feed_forward; V_ff as in resolved_rate.h; off by default]
//   qd   *= s = min(1, min_i qd_max_i / |qd_i|)
//   |det J_b,flange(q_cmd + qd dt)| < tol, or det J changes sign on the step (tool_frame.h)
//                                                     -> status singular, hold
//   q_cmd += qd dt.
//
// K_jt, dimensionally: read F = K_jt xi as a virtual spring wrench on the tool and
// qd = J_b^T F as the joint "torques" it produces, taken as joint rates. The rows of J_b are
// m/rad (linear) and rad/rad (angular), so K_p is in rad / (s m^2) (1/(s m^2) with rad
// dimensionless) and K_w in 1/s. They are not rates: the closed loop is
//   d/dt xi = -J_b J_b^T K_jt xi   (to first order),
// so an error component along an eigenvector of J_b J_b^T K_jt decays at its eigenvalue
// lambda_i (1/s), e.g. K_p sigma_i^2 for a linear direction with Jacobian gain sigma_i (m/rad).
//
// Why slower than resolved rate: resolved rate inverts J_b, so every direction decays at K.
// The transpose gives the rates lambda_i = eig(K_jt^(1/2) J_b J_b^T K_jt^(1/2)), spread by the
// squared conditioning of J_b (and changing with q), while discrete-time stability needs
// dt lambda_max < 2. With the gains set by the stiff (fast) direction, the soft directions
// converge lambda_max / lambda_min times slower. The spread depends only on K_p / K_w; at the
// drawing pose (home, 0.12 m pen) it is smallest, 28, near K_p / K_w = 5 m^-2 (a length of
// 0.45 m, about the arm's reach) and 58 at 1 m^-2. The defaults give lambda = 4.0 ... 109 1/s
// there (dt lambda_max = 0.87 at 125 Hz), against 20 1/s in every direction for ResolvedRate.
// Without feed-forward a moving reference is tracked with a lag: in steady state
// xi ~ (J_b J_b^T K_jt)^-1 V_b, i.e. V / lambda. The feed-forward flag removes that lag, at the
// price of inverting J_b (the singular check already guarantees |det J_b| >= tol there, so the
// inverse is bounded): it is the resolved-rate feed-forward with the transpose as the
// feedback, not the seed's algorithm, hence off by default.
// Pure computation: no clock, no I/O.
#include <Eigen/Geometry>

#include "controllers/pose_tracker.h"
#include "controllers/tool_frame.h"
#include "controllers/tool_reference.h"
#include "kinematics/robots.h"

namespace testbed::controllers {

struct JacobianTransposeParams {
  double position_gain_1_s_m2 = 100.0;  // K_p, rad / (s m^2), >= 0
  double rotation_gain_1_s = 20.0;      // K_w, 1/s, >= 0
  bool feed_forward = false;            // add J_b^-1 V_ff (see above); the seed has none
  // On |det J_b,flange| (m^3); see tool_frame.h for why that Jacobian. >= 0 (0
  // leaves only the sign-change check).
  double singularity_tolerance = 1e-4;
  // Per joint, > 0.
  Eigen::VectorXd max_joint_speed_rad_s = kinematics::ur5_spec().max_joint_speed_rad_s;
};

class JacobianTranspose : public PoseTracker {
 public:
  // Throws std::invalid_argument naming the parameter when one is out of range.
  JacobianTranspose(const Eigen::Isometry3d& X_flange_tool, JacobianTransposeParams params = {});

  void reset(const Eigen::VectorXd& q_rad) override;
  TrackerOutput update(const ToolReference& reference, double dt_s) override;
  const char* name() const override { return "jacobian_transpose"; }

  const Eigen::VectorXd& q_cmd_rad() const { return q_cmd_rad_; }
  const JacobianTransposeParams& params() const { return params_; }

 private:
  ToolFrame tool_;
  JacobianTransposeParams params_;
  Eigen::VectorXd q_cmd_rad_;
};

}  // namespace testbed::controllers
