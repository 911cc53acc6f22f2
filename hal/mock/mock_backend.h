#pragma once
// The mock backend: commands are copied to state, time advances by one period per tick.
// For controller and task tests without physics (ros2_control's mock components).
#include <functional>
#include <memory>

#include "hal/rig.h"

namespace testbed::hal::mock {

class MockClock : public Clock {
 public:
  explicit MockClock(double period_s) : period_s_(period_s) {}
  Result wait_for_tick() override;
  double time_s() const override { return time_s_; }
  double period_s() const override { return period_s_; }
  // Called on every tick, after time advanced (the arm applies its command here).
  void on_tick(std::function<void(double)> f) { listeners_.push_back(std::move(f)); }

 private:
  double period_s_;
  double time_s_ = 0.0;
  std::vector<std::function<void(double)>> listeners_;
};

class MockArm : public Arm {
 public:
  MockArm(std::string name, ArmInfo info, Eigen::VectorXd q_initial_rad,
          std::shared_ptr<MockClock> clock);
  const ArmInfo& info() const override { return info_; }
  Result read(ArmState& out) override;
  Result write(const ArmCommand& command) override;
  // The mock has no kinematics: the flange pose it reports comes from this function of q.
  void set_tool_pose_source(std::function<Eigen::Isometry3d(const Eigen::VectorXd&)> fk) {
    fk_ = std::move(fk);
    state_.X_base_tool0 = fk_(state_.q_rad);
  }
  int commands_received() const { return commands_received_; }
  bool supports_freedrive() const override { return true; }
  Result set_freedrive(bool on) override;
  bool freedrive() const { return freedrive_; }
  // A hand moving the arm in freedrive (tests): the joints jump there.
  void move_by_hand(const Eigen::VectorXd& q_rad);

 private:
  Result on_activate() override;
  Result on_deactivate() override;

  ArmInfo info_;
  std::shared_ptr<MockClock> clock_;
  ArmState state_;
  ArmCommand pending_;
  Eigen::VectorXd previous_target_rad_;
  std::function<Eigen::Isometry3d(const Eigen::VectorXd&)> fk_;
  bool has_pending_ = false;
  int commands_received_ = 0;
  bool freedrive_ = false;
};

class MockForceSensor : public ForceSensor {
 public:
  // Readings are stamped with the clock's time (any clock: a mock sensor can sit in a rig whose
  // arm is simulated or streams).
  MockForceSensor(std::string name, ForceSensorInfo info, std::shared_ptr<Clock> clock)
      : ForceSensor(std::move(name)), info_(std::move(info)), clock_(std::move(clock)) {}
  const ForceSensorInfo& info() const override { return info_; }
  Result read(ForceReading& reading) override;
  void set_force(const Eigen::Vector3d& force_N) { force_N_ = force_N; }

 private:
  ForceSensorInfo info_;
  std::shared_ptr<Clock> clock_;
  Eigen::Vector3d force_N_ = Eigen::Vector3d::Zero();
};

// A rig of one mock arm (and a mock tool-force sensor).
struct MockRig {
  std::shared_ptr<MockClock> clock;
  std::shared_ptr<MockArm> arm;
  std::shared_ptr<MockForceSensor> tool_force;
  std::unique_ptr<Rig> rig;
};
MockRig make_mock_rig(ArmInfo info, Eigen::VectorXd q_initial_rad, double period_s);

}  // namespace testbed::hal::mock
