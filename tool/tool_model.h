#pragma once
// The tool on the flange as the task knows it from the scenario: where its tip is at rest
// (tool0 frame) and its spring, so the contact point can be found from the measured force.
#include <Eigen/Geometry>

#include "scenario/scenario.h"

namespace testbed::tool {

struct ToolModel {
  Eigen::Isometry3d X_tool0_tip = Eigen::Isometry3d::Identity();  // tip at rest
  double stiffness_N_m = 500.0;
  double preload_N = 1.0;
  double travel_m = 0.006;
  double tip_mass_kg = 0.0;

  static ToolModel from(const scenario::ToolConfig& c);

  // Spring compression (m) for a measured axial contact force, given how the tool axis points
  // (base frame, base z up): F = k q + preload + m g cos(tool axis, down).
  double compression_m(double contact_force_N, const Eigen::Vector3d& tool_z_in_base) const;

  // Where the tip actually is: the rest tip moved back along the tool axis by the compression.
  Eigen::Vector3d tip_position_base(const Eigen::Isometry3d& X_base_tool0,
                                    double contact_force_N) const;
};

}  // namespace testbed::tool
