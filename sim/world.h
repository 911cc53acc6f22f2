#pragma once
// A MuJoCo world: the model and its data, owned through RAII handles.
//
// MuJoCo warnings (unstable simulation, constraint-buffer overflow, ...) are turned into
// errors: a simulation that warns is no longer trustworthy, so step() throws sim::SimError.
// Deterministic: MuJoCo is single-threaded here, so the same model, initial state and controls
// give the same trajectory bit for bit.
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace testbed::sim {

class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Loads an MJCF file; throws SimError naming the file and MuJoCo's message on failure.
ModelPtr load_model(const std::filesystem::path& mjcf_path);

class World {
 public:
  explicit World(const std::filesystem::path& mjcf_path);
  explicit World(ModelPtr model);

  const mjModel* model() const { return model_.get(); }
  mjModel* mutable_model() { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  mjData* mutable_data() { return data_.get(); }

  // Back to the model's reference state, or to a named keyframe; runs mj_forward.
  void reset();
  void reset_to_keyframe(const std::string& key_name);

  // One physics step. step1/step2 split it so forces that depend on the current state
  // (gravity compensation from qfrc_bias) can be applied in between (Euler integrator).
  void step();
  void step1();
  void step2();
  void forward();

  double time_s() const { return data_->time; }
  double timestep_s() const { return model_->opt.timestep; }

  // Name lookups; throw SimError naming the missing object and the model file.
  int id(mjtObj type, const std::string& name) const;
  int joint_qpos_address(const std::string& joint_name) const;
  int joint_dof_address(const std::string& joint_name) const;
  // A <custom><numeric> array from the model.
  std::vector<double> custom_numeric(const std::string& name) const;
  bool has(mjtObj type, const std::string& name) const;

  // Pose of a site in the world frame.
  Eigen::Isometry3d site_pose_W(const std::string& site_name) const;
  Eigen::Isometry3d site_pose_W(int site_id) const;

  // Sum of the normal contact forces (N) between the geoms of two bodies.
  double contact_normal_force_N(int body_a, int body_b) const;
  // Sum of the normal forces of every contact that involves a geom of this body (N).
  double contact_normal_force_on_body_N(int body) const;

  const std::string& source() const { return source_; }

 private:
  void check_warnings();

  ModelPtr model_;
  DataPtr data_;
  std::string source_;
  std::vector<int> warning_count_seen_;
};

}  // namespace testbed::sim
