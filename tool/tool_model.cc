#include "tool/tool_model.h"

#include <algorithm>

namespace testbed::tool {

namespace {
constexpr double kGravity_m_s2 = 9.81;
}

ToolModel ToolModel::from(const scenario::ToolConfig& c) {
  ToolModel t;
  t.X_tool0_tip.translation() << c.tip_offset_m[0], c.tip_offset_m[1], c.tip_offset_m[2];
  t.stiffness_N_m = c.spring_stiffness_N_m;
  t.preload_N = c.spring_preload_N;
  t.travel_m = c.travel_m;
  t.tip_mass_kg = c.tip_mass_kg;
  return t;
}

double ToolModel::compression_m(double contact_force_N,
                                const Eigen::Vector3d& tool_z_in_base) const {
  const double weight_along_axis_N = tip_mass_kg * kGravity_m_s2 * (-tool_z_in_base.z());
  const double q = (contact_force_N - preload_N - weight_along_axis_N) / stiffness_N_m;
  return std::clamp(q, 0.0, travel_m);
}

Eigen::Vector3d ToolModel::tip_position_base(const Eigen::Isometry3d& X_base_tool0,
                                             double contact_force_N) const {
  const Eigen::Vector3d tool_z = X_base_tool0.linear().col(2);
  const Eigen::Vector3d p_rest = (X_base_tool0 * X_tool0_tip).translation();
  return p_rest - compression_m(contact_force_N, tool_z) * tool_z;
}

}  // namespace testbed::tool
