#include "hal/mock/streaming_mock.h"

#include <fmt/format.h>

#include <thread>

namespace testbed::hal::mock {

namespace {

// Configure waits this long for the first packet, as a real backend waits for the controller's
// first state after connecting.
constexpr double kFirstPacketTimeoutS = 1.0;

template <class T>
Result wait_for_first(const LatestValue<T>& slot, const std::string& name) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(kFirstPacketTimeoutS);
  while (slot.sequence() == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      return Result::error(
          ErrorKind::connection,
          fmt::format("{}: no data within {} s of connecting", name, kFirstPacketTimeoutS));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return Result::ok();
}

// Starts the device's stream and waits for its first packet (configure); on failure nothing is
// left running.
template <class T>
Result open_stream(std::unique_ptr<StreamPeer>& peer, double rate_hz, const StreamFaults& faults,
                   std::function<void(double)> produce, std::function<void()> publish,
                   const LatestValue<T>& slot, const std::string& name) {
  peer = std::make_unique<StreamPeer>(rate_hz, faults, std::move(produce), std::move(publish));
  peer->start();
  if (Result r = wait_for_first(slot, name); !r) {
    peer->stop();
    peer.reset();
    return r;
  }
  return Result::ok();
}

void close_stream(std::unique_ptr<StreamPeer>& peer) {
  if (peer) peer->stop();
  peer.reset();
}

}  // namespace

StreamingMockArm::StreamingMockArm(
    std::string name, ArmInfo info, Eigen::VectorXd q_initial_rad, double rate_hz,
    StreamFaults faults, std::shared_ptr<PacketSignal> signal,
    std::function<Eigen::Isometry3d(const Eigen::VectorXd&)> flange_pose)
    : Arm(std::move(name)),
      info_(std::move(info)),
      rate_hz_(rate_hz),
      faults_(faults),
      signal_(std::move(signal)),
      flange_pose_(std::move(flange_pose)) {
  controller_state_.q_rad = std::move(q_initial_rad);
  controller_state_.qd_rad_s = Eigen::VectorXd::Zero(controller_state_.q_rad.size());
  if (flange_pose_) controller_state_.X_base_tool0 = flange_pose_(controller_state_.q_rad);
}

StreamingMockArm::~StreamingMockArm() {
  if (peer_) peer_->stop();
}

void StreamingMockArm::produce(double t_s) {
  ArmState s;
  {
    std::lock_guard<std::mutex> lock(controller_mutex_);
    ArmState& c = controller_state_;
    c.t_s = t_s;
    if (pending_) {
      // A perfect servo: at each packet the arm stands at the latest target.
      c.qd_rad_s = (pending_->q_rad - c.q_rad) * rate_hz_;
      c.q_rad = pending_->q_rad;
      pending_.reset();
      if (flange_pose_) c.X_base_tool0 = flange_pose_(c.q_rad);
    } else {
      c.qd_rad_s.setZero();
    }
    s = c;
  }
  next_packet_ = std::move(s);
}

Result StreamingMockArm::on_configure() {
  return open_stream(
      peer_, rate_hz_, faults_, [this](double t) { produce(t); },
      [this] {
        received_.store(next_packet_);
        if (signal_) signal_->notify();
      },
      received_, name());
}

Result StreamingMockArm::on_activate() {
  ArmState s;
  received_.load(s);
  previous_target_rad_ = s.q_rad;
  return Result::ok();
}

Result StreamingMockArm::on_cleanup() {
  close_stream(peer_);
  return Result::ok();
}

Result StreamingMockArm::read(ArmState& out) {
  if (state() == LifecycleState::unconfigured) {
    return Result::error(ErrorKind::refused, name() + ": read before configure");
  }
  received_.load(out);
  return Result::ok();
}

Result StreamingMockArm::write(const ArmCommand& command) {
  if (Result r = refuse_unless_active("write"); !r) return r;
  if (Result r = check_command(command, previous_target_rad_, 1.0 / rate_hz_); !r) {
    return enter_fault(r);
  }
  previous_target_rad_ = command.q_rad;
  std::lock_guard<std::mutex> lock(controller_mutex_);
  pending_ = command;
  return Result::ok();
}

double StreamingMockArm::seconds_since_update() const { return peer_ ? received_.age_s() : 0.0; }

StreamingMockForceSensor::StreamingMockForceSensor(std::string name, ForceSensorInfo info,
                                                   Eigen::Vector3d force_N, double rate_hz,
                                                   StreamFaults faults)
    : ForceSensor(std::move(name)),
      info_(std::move(info)),
      force_N_(force_N),
      rate_hz_(rate_hz),
      faults_(faults) {}

StreamingMockForceSensor::~StreamingMockForceSensor() {
  if (peer_) peer_->stop();
}

Result StreamingMockForceSensor::on_configure() {
  return open_stream(
      peer_, rate_hz_, faults_,
      [this](double t) {
        next_.t_s = t;
        next_.force_N = force_N_;
      },
      [this] { received_.store(next_); }, received_, name());
}

Result StreamingMockForceSensor::on_cleanup() {
  close_stream(peer_);
  return Result::ok();
}

Result StreamingMockForceSensor::read(ForceReading& out) {
  if (state() == LifecycleState::unconfigured) {
    return Result::error(ErrorKind::refused, name() + ": read before configure");
  }
  received_.load(out);
  return Result::ok();
}

double StreamingMockForceSensor::seconds_since_update() const {
  return peer_ ? received_.age_s() : 0.0;
}

}  // namespace testbed::hal::mock
