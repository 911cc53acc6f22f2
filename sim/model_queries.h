#pragma once
// Questions the layers above ask of a loaded model, answered in plain numbers (SI units, frames
// named): the home keyframe, the cameras and the offscreen buffer, where a site is in another
// site's frame, the tool's spring as the model has it, the contact's true stiffness, what hangs
// on the wrist sensor. The run's checks and metrics use them without any MuJoCo type.
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/world.h"

namespace testbed::sim {

// The joints' positions (rad) in the keyframe `key` (the arm's start pose in sim, the default
// home pose).
Eigen::VectorXd keyframe_joints(const World& world, const std::vector<std::string>& joints,
                                const std::string& key = "home");

std::vector<std::string> camera_names(const World& world);
bool has_camera(const World& world, const std::string& name);
bool has_site(const World& world, const std::string& name);

struct BufferSize {
  int width_px = 0;
  int height_px = 0;
};
// The model's offscreen framebuffer (visual/global offwidth, offheight): the largest render.
BufferSize offscreen_buffer(const World& world);

// The position (m) of site `site` in the frame of site `frame`.
Eigen::Vector3d site_position_in(const World& world, const std::string& site,
                                 const std::string& frame);

// The tool as the model has it: its spring joint (stiffness, preload, travel), its moving body's
// mass, and its tip site at rest in the flange frame (site tool0; the tool joint at q = 0).
struct ToolInModel {
  double stiffness_N_m = 0.0;
  double preload_N = 0.0;
  double travel_m = 0.0;
  double mass_kg = 0.0;
  Eigen::Vector3d p_tool0_tip_m = Eigen::Vector3d::Zero();
};
ToolInModel tool_in_model(const World& world, const std::string& joint, const std::string& body,
                          const std::string& tip_site);

// Two spring-damper joints in series (the probe's rubber on the plate's load cell), in their
// low-frequency limit: the contact's true stiffness and damping.
struct ContactTruth {
  double stiffness_N_m = 0.0;
  double damping_N_s_m = 0.0;
};
ContactTruth series_contact(const World& world, const std::string& joint_a,
                            const std::string& joint_b);

// What hangs on a force-torque sensor: the subtree of `body` (its mass, kg) and its centre of
// mass in the frame of site `sensor_site` (m), at the world's current state.
struct LoadOnSensor {
  double mass_kg = 0.0;
  Eigen::Vector3d p_site_com_m = Eigen::Vector3d::Zero();
};
LoadOnSensor load_on_sensor(const World& world, const std::string& body,
                            const std::string& sensor_site);

// The physics timestep (s) a model file declares, from the shared compiled copy.
double model_timestep_s(const std::filesystem::path& model_path, ModelUse use);

}  // namespace testbed::sim
