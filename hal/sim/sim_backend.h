#pragma once
// The MuJoCo backend: one sim::World shared by the devices of a rig. The clock's tick steps
// the physics through one control period; the arm is a position servo with velocity
// feed-forward and gravity/Coriolis compensation, as the real controllers do internally.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hal/rig.h"
#include "sim/world.h"

namespace testbed::hal::sim {

// Which model entities make up the devices of a cell.
struct SimCellSpec {
  std::filesystem::path model_path;
  std::vector<std::string> arm_joints;  // actuators carry the same names
  std::string base_site = "base";
  std::string tool0_site = "tool0";
  std::string initial_keyframe = "home";  // empty: the model's qpos0
  std::string tool_force_body;            // contact force on this body = the tool force
  double timestep_s = 0.0;                // 0: the model's own
  double control_period_s = 0.008;
};

class SimClock;
class SimArm;
class SimContactForceSensor;

class SimBackend {
 public:
  explicit SimBackend(const SimCellSpec& spec);  // throws testbed::sim::SimError
  ~SimBackend();

  std::unique_ptr<Rig> make_rig();
  const testbed::sim::World& world() const { return *world_; }
  testbed::sim::World& mutable_world() { return *world_; }
  int substeps_per_tick() const { return substeps_; }

  // Called after every tick with the world (renderer, ground-truth probes). Sim only.
  void add_observer(std::function<void(const testbed::sim::World&)> observer);

 private:
  friend class SimClock;
  std::shared_ptr<testbed::sim::World> world_;
  std::shared_ptr<SimClock> clock_;
  std::shared_ptr<SimArm> arm_;
  std::shared_ptr<SimContactForceSensor> tool_force_;
  int substeps_ = 1;
};

}  // namespace testbed::hal::sim
