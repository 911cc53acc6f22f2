#pragma once
// The interface every Cartesian tool-pose controller of the drawing task implements (seed 1,
// section 4: IK, resolved-rate, Jacobian-transpose; and the damped-least-squares DifferentialIk).
//
// Per control cycle: update(reference, dt) takes the reference for the instant the controller's
// current joint command stands for, and returns the command for one period later (position
// target + velocity feed-forward for a position-servoed arm). Pure computation: no clock, no I/O.
// A controller that cannot go on (near a singularity, no IK solution) says so in `status` and
// returns a hold command (its current command, zero velocity); it never returns NaN.
#include <Eigen/Core>
#include <string>

#include "controllers/tool_reference.h"

namespace testbed::controllers {

enum class TrackerStatus {
  ok,
  singular,     // |det J| below the tolerance: stop (safety error)
  no_solution,  // IK found no solution for the reference pose
};

const char* to_string(TrackerStatus s);

struct TrackerOutput {
  Eigen::VectorXd q_cmd_rad;
  Eigen::VectorXd qd_cmd_rad_s;
  TrackerStatus status = TrackerStatus::ok;
  std::string message;              // why, with the values, when status != ok
  double position_error_m = 0.0;    // |p_ref - p(q_cmd)| before this update
  double rotation_error_rad = 0.0;  // angle of R_ref^T R(q_cmd) before this update
  double jacobian_determinant = 0.0;
  double speed_scale = 1.0;  // < 1 when the joint speed limits scaled the step
};

class PoseTracker {
 public:
  virtual ~PoseTracker() = default;
  // Starts at the given joints (the measured ones, or the last command).
  virtual void reset(const Eigen::VectorXd& q_rad) = 0;
  virtual TrackerOutput update(const ToolReference& reference, double dt_s) = 0;
  virtual const char* name() const = 0;
};

}  // namespace testbed::controllers
