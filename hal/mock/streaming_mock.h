#pragma once
// The `mock_rt` backend: mock devices that stream on their own thread at their own rate, as a
// networked robot controller or sensor does, with injectable faults (hal/mock/stream_peer.h).
// The arm is a perfect servo (the state is the latest target, one period later); its packets
// pace the rig's real-time clock. For tests and benchmarks of the real-time loop.
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

#include "hal/latest_value.h"
#include "hal/mock/stream_peer.h"
#include "hal/realtime_clock.h"
#include "hal/rig.h"

namespace testbed::hal::mock {

class StreamingMockArm : public Arm {
 public:
  StreamingMockArm(std::string name, ArmInfo info, Eigen::VectorXd q_initial_rad, double rate_hz,
                   StreamFaults faults, std::shared_ptr<PacketSignal> signal,
                   std::function<Eigen::Isometry3d(const Eigen::VectorXd&)> flange_pose = {});
  ~StreamingMockArm() override;
  const ArmInfo& info() const override { return info_; }
  Result read(ArmState& out) override;
  Result write(const ArmCommand& command) override;
  double seconds_since_update() const override;
  long packets_sent() const { return peer_ ? peer_->sent() : 0; }
  long packets_dropped() const { return peer_ ? peer_->dropped() : 0; }

 private:
  Result on_configure() override;
  Result on_activate() override;
  Result on_cleanup() override;
  void produce(double t_s);  // the peer thread

  ArmInfo info_;
  double rate_hz_;
  StreamFaults faults_;
  std::shared_ptr<PacketSignal> signal_;
  std::function<Eigen::Isometry3d(const Eigen::VectorXd&)> flange_pose_;
  std::unique_ptr<StreamPeer> peer_;
  LatestValue<ArmState> received_;  // what the "network" delivered
  // The controller side (peer thread), under its own lock.
  std::mutex controller_mutex_;
  ArmState controller_state_;
  std::optional<ArmCommand> pending_;
  Eigen::VectorXd previous_target_rad_;  // control thread only
  ArmState next_packet_;                 // peer thread only: produced, about to be published
};

class StreamingMockForceSensor : public ForceSensor {
 public:
  StreamingMockForceSensor(std::string name, ForceSensorInfo info, Eigen::Vector3d force_N,
                           double rate_hz, StreamFaults faults);
  ~StreamingMockForceSensor() override;
  const ForceSensorInfo& info() const override { return info_; }
  Result read(ForceReading& out) override;
  double seconds_since_update() const override;

 private:
  Result on_configure() override;
  Result on_cleanup() override;

  ForceSensorInfo info_;
  Eigen::Vector3d force_N_;
  double rate_hz_;
  StreamFaults faults_;
  std::unique_ptr<StreamPeer> peer_;
  ForceReading next_;  // peer thread only
  LatestValue<ForceReading> received_;
};

}  // namespace testbed::hal::mock
