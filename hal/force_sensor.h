#pragma once
// A force (or force/torque) sensor: the pen or probe contact force, a plate load cell, a wrist
// F/T sensor. Each reports in its own frame, named in info().
#include <Eigen/Core>
#include <string>

#include "hal/device.h"

namespace testbed::hal {

struct ForceSensorInfo {
  std::string frame;  // e.g. "tool0" (force along +z = pressing on the tip), "plate"
  int axes = 1;       // 1: force along the frame's z only; 3: force; 6: force and torque
  // How old a reading is when read (transport delay and filter group delay; the datasheet's
  // latency on hardware), so motion can be matched to the force it caused.
  double latency_s = 0.0;
};

struct ForceReading {
  double t_s = 0.0;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();
};

class ForceSensor : public Device {
 public:
  using Device::Device;
  virtual const ForceSensorInfo& info() const = 0;
  // The latest reading (refreshed by the clock's tick); never blocks.
  virtual Result read(ForceReading& reading) = 0;
};

}  // namespace testbed::hal
