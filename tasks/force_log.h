#pragma once
// The columns of a force-control run's log.csv, shared by every plant the force loop runs on
// (the robot through the HAL, tasks/force_task.h; a linear model, tasks/linear_plant_run.h), so
// report/ and analysis read one layout whatever produced it. A plant without a quantity writes
// NaN in its column rather than leaving the column out.
//   t_s                  time [s]: sim/clock time on the robot, since force control on a model
//   phase                ForcePhase as a number (0 move_home .. 4 retract)
//   force_ref_N          force reference [N]; NaN outside force_control
//   force_measured_N     the loop sensor's reading (tared from the approach on) [N]
//   force_true_N         the noise-free force at the loop sensor [N]; NaN on hardware
//   velocity_cmd_m_s     controller output along the tool axis [m/s]
//   position_cmd_m       its integral, the tool reference along the axis [m]
//   position_measured_m  measured tool position along the axis [m]
//   rls_stiffness_N_m, rls_damping_N_s_m, rls_offset_N   impedance RLS estimates
//   qp_iterations        MPC solver iterations
//   speed_scale          pose tracker's joint-speed scaling (1 = unlimited)
//   plate_force_N, wrist_force_z_N, plate_force_true_N, wrist_force_true_N   both cell sensors
//   q_<joint>_rad, q_cmd_<joint>_rad   measured and commanded joints, one per joint name
//   tip_x_m, tip_y_m, tip_z_m          measured tool tip in the robot base frame
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "tasks/control_loop.h"

namespace testbed::tasks {

// The log's and the metrics' empty value (no reading, no estimate, no truth on hardware): the
// one every task file uses.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> force_log_columns(const std::vector<std::string>& joint_names);

// Appends the columns after speed_scale: both cell sensors' readings (NaN where the rig has
// none) and truths, the measured and commanded joints, the measured tip (base frame).
void append_force_log_tail(const CycleInput& in, double plate_true_N, double wrist_true_N,
                           const Eigen::VectorXd& q_cmd_rad, const Eigen::Vector3d& p_base_tip_m,
                           std::vector<double>& row);

}  // namespace testbed::tasks
