#pragma once
// Force sensors of the sim backend (internal to hal/sim): a true force read off the model, put
// through the sensor's measurement chain (sensing::SensorModel: bias, noise, ADC, moving average,
// delay, sample-and-hold), one chain per axis, stepped at the physics rate by the clock.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "hal/force_sensor.h"
#include "sensing/sensor_model.h"
#include "sim/world.h"

namespace testbed::hal::sim {

class SimModelledForceSensor : public ForceSensor {
 public:
  // The true force (N) in the sensor's frame, from the world as it is now.
  using TrueForce = std::function<Eigen::Vector3d(const testbed::sim::World&)>;

  // params.update_rate_hz must be the physics rate; axis a uses seed + a.
  SimModelledForceSensor(std::string name, ForceSensorInfo info,
                         std::shared_ptr<testbed::sim::World> world, TrueForce truth,
                         const sensing::SensorModelParams& params, std::uint32_t seed);

  const ForceSensorInfo& info() const override { return info_; }
  Result read(ForceReading& out) override;

  // Physics side: one more physics step has happened (the clock calls this after every step,
  // and once at construction for t = 0, so samples fall on the ends of control periods).
  void on_physics_step();
  // Whether the next on_physics_step() samples (and so reads its true force).
  bool samples_on_next_step() const;
  // Ground truth of the last physics step (sim only).
  const Eigen::Vector3d& true_force_N() const { return true_force_N_; }

  // Makes it a 6-axis F/T sensor: the torque (N m, same frame) through chains of its own
  // (seeds seed + 3 .. seed + 5, so the force chains' noise is unchanged).
  void add_torque(TrueForce torque_truth, const sensing::SensorModelParams& params,
                  std::uint32_t seed);
  const Eigen::Vector3d& true_torque_Nm() const { return true_torque_Nm_; }

 private:
  ForceSensorInfo info_;
  std::shared_ptr<testbed::sim::World> world_;
  TrueForce truth_;
  std::vector<sensing::SensorModel> chains_;  // one per axis
  Eigen::Vector3d true_force_N_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d measured_force_N_ = Eigen::Vector3d::Zero();
  TrueForce torque_truth_;
  std::vector<sensing::SensorModel> torque_chains_;
  Eigen::Vector3d true_torque_Nm_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d measured_torque_Nm_ = Eigen::Vector3d::Zero();
};

// Load cell on a slide joint (spring + damper): F = k q, q the joint's compression (the spring's
// own weight preload is in springref, so the reading is tared at q = 0). Axis z of `frame`.
SimModelledForceSensor::TrueForce load_cell_force(const testbed::sim::World& world, int joint_id);
// A MuJoCo <force> sensor at a site between a tool and the flange: +z is the tool pressed
// towards the flange (a compressive tip force reads positive, like the pen's); the tool's own
// weight is in the reading (the task's tare removes it).
SimModelledForceSensor::TrueForce wrist_force(const testbed::sim::World& world, int sensor_id);
// The MuJoCo <torque> sensor at the same site, same sign convention.
SimModelledForceSensor::TrueForce wrist_torque(const testbed::sim::World& world, int sensor_id);

}  // namespace testbed::hal::sim
