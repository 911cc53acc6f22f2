#pragma once
// The `abb` backend's devices: the arm (joint targets streamed over EGM, one EgmSensor per
// EgmRobot) and the robot's force sensor as EGM's measuredForce brings it (tool_force, wrist),
// both on one AbbConnection.
//
// measuredForce is only sent while the IRC5's Force Control option is active (fcActive): on a
// robot without it, give the loop's sensor a backend of its own (serial, mock). `testbed
// virtual abb` reports its simulated wrist sensor there. The six values are taken as the force
// and torque the tool applies, in the tool0 frame (Fz > 0: pressing along the tool axis), the
// sim's convention; check the sign of a real sensor before the first run.
#include <memory>

#include "hal/abb/abb_connection.h"
#include "hal/arm.h"
#include "hal/force_sensor.h"

namespace testbed::hal::abb {

class AbbArm : public Arm {
 public:
  AbbArm(std::string name, ArmInfo info, std::shared_ptr<AbbConnection> connection);
  const ArmInfo& info() const override { return info_; }
  Result read(ArmState& out) override;
  Result write(const ArmCommand& command) override;
  double seconds_since_update() const override;

 private:
  Result on_configure() override;
  Result on_activate() override;
  Result on_deactivate() override;
  Result on_cleanup() override;

  ArmInfo info_;
  std::shared_ptr<AbbConnection> connection_;
  Eigen::VectorXd previous_target_rad_;
};

class AbbForceSensor : public ForceSensor {
 public:
  AbbForceSensor(std::string name, std::shared_ptr<AbbConnection> connection);
  const ForceSensorInfo& info() const override { return info_; }
  Result read(ForceReading& out) override;
  double seconds_since_update() const override;

 private:
  Result on_configure() override;
  Result on_cleanup() override;
  ForceSensorInfo info_{"tool0", 6, 0.0};
  std::shared_ptr<AbbConnection> connection_;
};

}  // namespace testbed::hal::abb
