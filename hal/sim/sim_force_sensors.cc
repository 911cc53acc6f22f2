#include "hal/sim/sim_force_sensors.h"

#include <algorithm>

#include <fmt/format.h>

namespace testbed::hal::sim {

SimModelledForceSensor::SimModelledForceSensor(std::string name, ForceSensorInfo info,
                                               std::shared_ptr<testbed::sim::World> world,
                                               TrueForce truth,
                                               const sensing::SensorModelParams& params,
                                               std::uint32_t seed)
    : ForceSensor(std::move(name)),
      info_(std::move(info)),
      world_(std::move(world)),
      truth_(std::move(truth)) {
  const int axes = info_.axes >= 3 ? 3 : 1;
  chains_.reserve(static_cast<size_t>(axes));
  for (int a = 0; a < axes; ++a) {
    chains_.emplace_back(params, seed + static_cast<std::uint32_t>(a));
  }
  on_physics_step();
}

bool SimModelledForceSensor::samples_on_next_step() const {
  // Every chain has the sensor's rate and phase; the torque's are built from the same params.
  return std::any_of(chains_.begin(), chains_.end(),
                     [](const sensing::SensorModel& c) { return c.samples_on_next_step(); }) ||
         std::any_of(torque_chains_.begin(), torque_chains_.end(),
                     [](const sensing::SensorModel& c) { return c.samples_on_next_step(); });
}

void SimModelledForceSensor::on_physics_step() {
  true_force_N_ = truth_(*world_);
  if (chains_.size() == 1) {
    measured_force_N_ = Eigen::Vector3d(0.0, 0.0, chains_[0].step(true_force_N_.z()));
  } else {
    for (Eigen::Index a = 0; a < 3; ++a) {
      measured_force_N_[a] = chains_[static_cast<size_t>(a)].step(true_force_N_[a]);
    }
  }
  if (torque_truth_) {
    true_torque_Nm_ = torque_truth_(*world_);
    for (Eigen::Index a = 0; a < 3; ++a) {
      measured_torque_Nm_[a] = torque_chains_[static_cast<size_t>(a)].step(true_torque_Nm_[a]);
    }
  }
}

void SimModelledForceSensor::add_torque(TrueForce torque_truth,
                                        const sensing::SensorModelParams& params,
                                        std::uint32_t seed) {
  torque_truth_ = std::move(torque_truth);
  torque_chains_.clear();
  for (std::uint32_t a = 0; a < 3; ++a) torque_chains_.emplace_back(params, seed + 3u + a);
  info_.axes = 6;
  // The force chains have already taken their sample for t = 0; the torque's joins it.
  true_torque_Nm_ = torque_truth_(*world_);
  for (Eigen::Index a = 0; a < 3; ++a) {
    measured_torque_Nm_[a] = torque_chains_[static_cast<size_t>(a)].step(true_torque_Nm_[a]);
  }
}

Result SimModelledForceSensor::read(ForceReading& out) {
  if (state() == LifecycleState::unconfigured) {
    return Result::error(ErrorKind::refused, name() + ": read before configure");
  }
  out.t_s = world_->time_s();
  out.force_N = measured_force_N_;
  out.torque_Nm = measured_torque_Nm_;
  return Result::ok();
}

SimModelledForceSensor::TrueForce load_cell_force(const testbed::sim::World& world, int joint_id) {
  const mjModel* m = world.model();
  if (m->jnt_type[joint_id] != mjJNT_SLIDE) {
    throw testbed::sim::SimError(
        fmt::format("{}: load-cell joint {} is not a slide joint", world.source(), joint_id));
  }
  const int qpos = m->jnt_qposadr[joint_id];
  return [joint_id, qpos](const testbed::sim::World& w) {
    // Read the stiffness each time: a scenario may have changed it after loading.
    return Eigen::Vector3d(0.0, 0.0, w.model()->jnt_stiffness[joint_id] * w.data()->qpos[qpos]);
  };
}

SimModelledForceSensor::TrueForce wrist_force(const testbed::sim::World& world, int sensor_id) {
  const mjModel* m = world.model();
  if (m->sensor_type[sensor_id] != mjSENS_FORCE) {
    throw testbed::sim::SimError(
        fmt::format("{}: sensor {} is not a <force> sensor", world.source(), sensor_id));
  }
  const int adr = m->sensor_adr[sensor_id];
  return [adr](const testbed::sim::World& w) {
    const mjtNum* f = w.data()->sensordata + adr;
    // MuJoCo's <force> at a site on the tool body, in the site frame: at rest the hanging
    // probe reads -m g along the tool z (pointing down), and a tip pressed on a surface reads
    // +F along z (pinned by tests/hal/sim_force_sensors_test.cc against the plate's load cell).
    return Eigen::Vector3d(f[0], f[1], f[2]);
  };
}

SimModelledForceSensor::TrueForce wrist_torque(const testbed::sim::World& world, int sensor_id) {
  const mjModel* m = world.model();
  if (m->sensor_type[sensor_id] != mjSENS_TORQUE) {
    throw testbed::sim::SimError(
        fmt::format("{}: sensor {} is not a <torque> sensor", world.source(), sensor_id));
  }
  const int adr = m->sensor_adr[sensor_id];
  return [adr](const testbed::sim::World& w) {
    const mjtNum* t = w.data()->sensordata + adr;
    return Eigen::Vector3d(t[0], t[1], t[2]);
  };
}

}  // namespace testbed::hal::sim
