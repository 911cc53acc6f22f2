#pragma once
// The pen-tip (tool) frame of the UR5 and the pieces the three seed controllers (seed 1,
// section 4: IkController, ResolvedRate, JacobianTranspose) share.
//
// Frames: base, flange (UR's tool0, the last DH frame) and tool (the pen tip), fixed to the
// flange by X_flange_tool (seed 1, 3.2: a pure offset such as 0.12 m along the flange z).
//   X_base_tool(q)  = X_base_flange(q) X_flange_tool                 (PoE forward kinematics)
//   J_b,tool(q)     = Ad(X_flange_tool^-1) J_b,flange(q)             (body Jacobian of the tool)
//   V_b,tool        = J_b,tool q_dot, with V_b^ = X_base_tool^-1 d/dt X_base_tool.
// Singularity measure: det J_b,flange (6 x 6, rows [v m; w rad] per rad). It is the seed's
// measure (the body Jacobian of the UR5 object's end effector, tool0) and it does not depend
// on the tool offset or on the frame it is written in: det Ad(X) = det(R)^2 = 1 for every
// rigid X, so det J_b,tool = det J_b,flange = det J_s. For the UR5 it factors as
//   det J = a2 a3 sin(theta3) sin(theta5) (a2 cos(theta2) + a3 cos(theta2 + theta3)
//                                          + d5 sin(theta2 + theta3 + theta4))     (m^3)
// (UR's signed DH lengths, a2 and a3 < 0; pinned by tool_frame_test)
// so |det J| < tol flags the elbow (theta3 = 0, pi), wrist (theta5 = 0, pi) and shoulder
// (wrist centre on axis 1) singularities. The seed's tolerance 1e-4 m^3 is about 2e-3 rad of
// theta5 at the drawing pose (|det J| ~ 0.05 m^3 there).
#include <Eigen/Geometry>
#include <string>

#include "controllers/pose_tracker.h"
#include "controllers/tool_reference.h"
#include "kinematics/poe_chain.h"
#include "kinematics/se3.h"

namespace testbed::controllers {

class ToolFrame {
 public:
  // UR5 kinematics (ur5_poe()) with the tool at X_flange_tool.
  explicit ToolFrame(const Eigen::Isometry3d& X_flange_tool);

  const Eigen::Isometry3d& X_flange_tool() const { return X_flange_tool_; }
  int dof() const { return chain_.dof(); }

  Eigen::Isometry3d X_base_tool(const Eigen::VectorXd& q_rad) const;
  // The flange pose that puts the tool at X_base_tool: X_base_tool X_flange_tool^-1.
  Eigen::Isometry3d X_base_flange_for(const Eigen::Isometry3d& X_base_tool) const;

  kinematics::Matrix6d body_jacobian_flange(const Eigen::VectorXd& q_rad) const;
  // Ad(X_flange_tool^-1) J_b,flange.
  kinematics::Matrix6d body_jacobian_tool(const Eigen::VectorXd& q_rad) const;
  // Ad(X_flange_tool^-1): J_b,tool = Ad_tool_flange() J_b,flange.
  const kinematics::Matrix6d& Ad_tool_flange() const { return Ad_tool_flange_; }

 private:
  kinematics::PoeChain chain_;
  Eigen::Isometry3d X_flange_tool_;
  kinematics::Matrix6d Ad_tool_flange_;
};

// ---- Helpers shared by the three controllers (free functions, no state). ----

// The reference pose one period ahead, propagated by its own velocity (first order):
//   p(t + dt) = p + v dt,   R(t + dt) = exp(w dt) R     (v, w in the base frame).
// Exact for constant velocity; for the quintic line the error is a dt^2 / 2 (< 1e-6 m).
Eigen::Isometry3d propagate_reference(const ToolReference& reference, double dt_s);

// The reference velocity as a body twist of the CURRENT tool frame: the rigid velocity field
// of the reference motion evaluated at the current tool origin, in current tool axes,
//   V_ff = Ad(X_base_cur^-1) V_s,   V_s = [v - w x p_ref; w]  (spatial twist of the reference).
// Equals the desired frame's own body twist Ad(X_cur^-1 X_ref) V_b,ref; with zero error, R^T v
// and R^T w.
kinematics::Vector6d body_feed_forward(const ToolReference& reference,
                                       const Eigen::Isometry3d& X_base_cur);

// min(1, min_i max_i / |qd_i|): the factor that brings the fastest joint, relative to its limit,
// down to the limit (the whole vector is scaled, so the direction is kept).
double speed_limit_scale(const Eigen::VectorXd& qd_rad_s, const Eigen::VectorXd& max_rad_s);

// Throws std::invalid_argument("<who>: <what> ...") unless max_rad_s has `dof` finite entries > 0
// and the tolerance is finite and >= 0.
void check_common_params(const char* who, int dof, double singularity_tolerance,
                         const Eigen::VectorXd& max_joint_speed_rad_s);
// Throws std::invalid_argument naming `name` unless value is finite and >= 0.
void check_gain(const char* who, const char* name, double value);
// Throws std::invalid_argument unless dt_s is finite and > 0 and the reference is finite;
// std::logic_error if the controller was not reset (q_cmd has the wrong size).
void check_update_args(const char* who, int dof, const Eigen::VectorXd& q_cmd_rad,
                       const ToolReference& reference, double dt_s);

// Position and rotation error of X_base_cur against the reference (TrackerOutput semantics).
void fill_errors(const Eigen::Isometry3d& X_base_ref, const Eigen::Isometry3d& X_base_cur,
                 TrackerOutput& out);

// "|det J| = 3.20e-05 below 1e-04" (with an optional prefix, e.g. "at the next command: ").
std::string singular_message(const char* prefix, double det, double tolerance);

// Why the step q_cmd -> q_next must be refused, or "" if it need not: |det J(q_next)| < tol
// ("at the next command: |det J| = ..."), or det J changes sign between the two ("det J changes
// sign ...": det J is continuous in q, so the straight joint step crosses det J = 0 even when
// both ends lie outside the band; a speed-limited step of pi rad/s * 8 ms = 0.025 rad would
// otherwise jump over the ~1e-3 rad wide band of the 1e-4 tolerance).
std::string singular_step_message(double det_cmd, double det_next, double tolerance);

// A hold: q_cmd unchanged, qd = 0, status and message set, speed_scale 1 (nothing scaled).
void make_hold(const Eigen::VectorXd& q_cmd_rad, TrackerStatus status, std::string message,
               TrackerOutput& out);

// reset() of every controller: 6 finite joint angles become the command, else
// std::invalid_argument naming the controller.
void reset_command(const char* who, const ToolFrame& tool, const Eigen::VectorXd& q_rad,
                   Eigen::VectorXd& q_cmd_rad);

// The start of every controller's update: checks the arguments, fills the errors of the current
// command against the reference and det J there. Returns false (out is then a singular hold)
// when |det J| is below the tolerance. X_base_tool and J_flange are those at q_cmd.
struct StepStart {
  Eigen::Isometry3d X_base_tool;
  kinematics::Matrix6d J_flange;
};
bool begin_step(const char* who, const ToolFrame& tool, const Eigen::VectorXd& q_cmd_rad,
                const ToolReference& reference, double dt_s, double singularity_tolerance,
                StepStart& start, TrackerOutput& out);

// The end of every controller's update: scales qd to the speed limits, refuses (as a hold) a
// step whose next command would enter or cross the singular band, else commits it:
// q_cmd += qd dt. out.jacobian_determinant must hold det J at the current q_cmd.
void take_step(const ToolFrame& tool, Eigen::VectorXd qd_rad_s, double dt_s,
               double singularity_tolerance, const Eigen::VectorXd& max_joint_speed_rad_s,
               Eigen::VectorXd& q_cmd_rad, TrackerOutput& out);

}  // namespace testbed::controllers
