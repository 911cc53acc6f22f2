#pragma once
// Inverse-kinematics controller (seed 1, section 4.1, Algorithm 3) for the UR5's tool frame.
//
// Per cycle, with the controller's own joint command q_cmd (the integrator state) and the
// reference for the instant q_cmd stands for (the output is the command one period later):
//   1. |det J_b,flange(q_cmd)| < tol                 -> status singular, hold (seed line 6)
//   2. X_des = reference propagated one period by its velocity (tool_frame.h), so that the
//      returned command stands for the same instant as its reference (without this the
//      command lags the reference by v dt, 160 um at 20 mm/s and 125 Hz); with V = 0 this is
//      the seed's g_desired
//   3. q_new = closest_solution(Ur5Ik::solve(X_des X_flange_tool^-1, q_cmd), q_cmd)
//                                                    (seed lines 9-10; none -> no_solution, hold)
//   4. qd = (q_new - q_cmd) / dt                     (seed line 11: a dead-beat gain of 1/dt)
//      qd *= s = min(1, min_i qd_max_i / |qd_i|)     (speed limits: a far target is approached
//                                                     along the joint-space line at the limit)
//   5. |det J_b,flange(q_cmd + qd dt)| < tol, or det J changes sign on the step (tool_frame.h)
//                                                    -> status singular, hold (the command never
//                                                       enters or jumps the singular band)
//   6. q_cmd += qd dt.
// The seed's Algorithm 3 uses 0.01 on line 6 and section 3.4 uses 1e-4; the default here is
// the 1e-4 (m^3) of 3.4, used by all three controllers. Pure computation: no clock, no I/O.
#include <Eigen/Geometry>

#include "controllers/pose_tracker.h"
#include "controllers/tool_frame.h"
#include "controllers/tool_reference.h"
#include "kinematics/robots.h"
#include "kinematics/ur5_ik.h"

namespace testbed::controllers {

struct IkControllerParams {
  // On |det J_b,flange| (m^3); see tool_frame.h for why that Jacobian. >= 0 (0
  // leaves only the sign-change check).
  double singularity_tolerance = 1e-4;
  // Per joint, > 0.
  Eigen::VectorXd max_joint_speed_rad_s = kinematics::ur5_spec().max_joint_speed_rad_s;
};

class IkController : public PoseTracker {
 public:
  // Throws std::invalid_argument naming the parameter when one is out of range.
  IkController(const Eigen::Isometry3d& X_flange_tool, IkControllerParams params = {});

  void reset(const Eigen::VectorXd& q_rad) override;
  TrackerOutput update(const ToolReference& reference, double dt_s) override;
  const char* name() const override { return "ik_controller"; }

  const Eigen::VectorXd& q_cmd_rad() const { return q_cmd_rad_; }
  const IkControllerParams& params() const { return params_; }

 private:
  ToolFrame tool_;
  IkControllerParams params_;
  kinematics::Ur5Ik ik_;
  Eigen::VectorXd q_cmd_rad_;
};

}  // namespace testbed::controllers
