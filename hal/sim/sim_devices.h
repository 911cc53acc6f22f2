#pragma once
// The devices of the sim backend (internal to hal/sim).
#include <functional>
#include <memory>

#include "hal/rig.h"
#include "hal/sim/sim_backend.h"
#include "sim/world.h"

namespace testbed::hal::sim {

class SimArm : public Arm {
 public:
  SimArm(std::string name, std::shared_ptr<testbed::sim::World> world, const SimCellSpec& spec);
  const ArmInfo& info() const override { return info_; }
  Result read(ArmState& out) override;
  Result write(const ArmCommand& command) override;

  // Physics side, called by the clock: before each substep (after mj_step1) sets ctrl and
  // gravity compensation; fraction in (0, 1] of the way through the control period.
  void apply_servo(double fraction);
  void end_of_tick();
  void refresh_state();

 private:
  Result on_activate() override;
  Result on_deactivate() override;
  void hold_here();

  std::shared_ptr<testbed::sim::World> world_;
  ArmInfo info_;
  double period_s_;
  std::vector<int> qpos_adr_, dof_adr_, actuator_id_;
  int base_site_ = -1, tool0_site_ = -1;
  Eigen::VectorXd target_start_rad_, target_end_rad_, target_qd_rad_s_;
  ArmState state_;
};

class SimContactForceSensor : public ForceSensor {
 public:
  SimContactForceSensor(std::string name, std::shared_ptr<testbed::sim::World> world, int body_id);
  const ForceSensorInfo& info() const override { return info_; }
  Result read(ForceReading& out) override;

 private:
  std::shared_ptr<testbed::sim::World> world_;
  int body_id_;
  ForceSensorInfo info_{"tool0", 1};
};

class SimClock : public Clock {
 public:
  SimClock(std::shared_ptr<testbed::sim::World> world, double period_s, int substeps);
  Result wait_for_tick() override;
  double time_s() const override { return world_->time_s(); }
  double period_s() const override { return period_s_; }
  void set_arm(SimArm* arm) { arm_ = arm; }
  void add_observer(std::function<void(const testbed::sim::World&)> o) {
    observers_.push_back(std::move(o));
  }
  // Called after every physics step, with the world at the end of it (modelled sensors).
  void add_physics_step_listener(std::function<void()> l) {
    step_listeners_.push_back(std::move(l));
  }
  // A listener that reads MuJoCo's sensors (mjData.sensordata) says, before each step, whether
  // it will read them after it. MuJoCo computes its sensors only for steps someone reads
  // (mjDSBL_SENSOR otherwise): they are outputs, nothing in the dynamics reads them, so the
  // trajectory is the same bit for bit. The end of the period always has them (forward()).
  void add_sensor_reader(std::function<bool()> reads_after_next_step) {
    sensor_readers_.push_back(std::move(reads_after_next_step));
  }

 private:
  std::shared_ptr<testbed::sim::World> world_;
  double period_s_;
  int substeps_;
  SimArm* arm_ = nullptr;
  std::vector<std::function<void(const testbed::sim::World&)>> observers_;
  std::vector<std::function<void()>> step_listeners_;
  std::vector<std::function<bool()>> sensor_readers_;
};

}  // namespace testbed::hal::sim
