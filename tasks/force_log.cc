#include "tasks/force_log.h"

#include <limits>

namespace testbed::tasks {

std::vector<std::string> force_log_columns(const std::vector<std::string>& joint_names) {
  std::vector<std::string> c{"t_s",
                             "phase",
                             "force_ref_N",
                             "force_measured_N",
                             "force_true_N",
                             "velocity_cmd_m_s",
                             "position_cmd_m",
                             "position_measured_m",
                             "rls_stiffness_N_m",
                             "rls_damping_N_s_m",
                             "rls_offset_N",
                             "qp_iterations",
                             "speed_scale",
                             "plate_force_N",
                             "wrist_force_z_N",
                             "plate_force_true_N",
                             "wrist_force_true_N"};
  for (const std::string& j : joint_names) c.push_back("q_" + j + "_rad");
  for (const std::string& j : joint_names) c.push_back("q_cmd_" + j + "_rad");
  for (const char* a : {"x", "y", "z"}) c.push_back(std::string("tip_") + a + "_m");
  return c;
}

void append_force_log_tail(const CycleInput& in, double plate_true_N, double wrist_true_N,
                           const Eigen::VectorXd& q_cmd_rad, const Eigen::Vector3d& p_base_tip_m,
                           std::vector<double>& row) {
  const hal::ForceReading* plate = in.sensor("plate");
  const hal::ForceReading* wrist = in.sensor("wrist");
  row.insert(row.end(), {plate ? plate->force_N.z() : kNaN, wrist ? wrist->force_N.z() : kNaN,
                         plate_true_N, wrist_true_N});
  const Eigen::VectorXd& q = in.arm->q_rad;
  row.insert(row.end(), q.data(), q.data() + q.size());
  row.insert(row.end(), q_cmd_rad.data(), q_cmd_rad.data() + q_cmd_rad.size());
  row.insert(row.end(), {p_base_tip_m.x(), p_base_tip_m.y(), p_base_tip_m.z()});
}

}  // namespace testbed::tasks
