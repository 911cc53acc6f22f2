#pragma once
// One UR controller as the `ur` backend sees it: the dashboard (readiness, power, brakes), RTDE
// (state in at the loop's rate, the control program's registers out) and the script port (the
// control program, protocols/urscript). Shared by the arm and the tool force sensor of a
// rig; its receive thread stores each state and notifies the loop's clock.
//
// Readiness before anything moves, in the order a person at the pendant would check: the
// controller answers, is in remote control (e-Series), has no protective or emergency stop, is
// powered with brakes released (or powers on and releases them when told to), and runs our
// control program. Each failure says what is wrong and what to do.
#include <Eigen/Geometry>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "hal/latest_value.h"
#include "hal/link_fault.h"
#include "hal/realtime_clock.h"
#include "hal/result.h"
#include "hal/ur/dashboard_client.h"
#include "hal/ur/rtde_client.h"
#include "hal/ur/ur_config.h"
#include "protocols/rtde/rtde_codec.h"
#include "protocols/urscript/control_program.h"

namespace testbed::hal::ur {

// The connection's options: the scenario's section (devices.arm.ur), and the loop's period
// (the output recipe's rate and servoj's time are derived from it, in ur_connection.cc).
struct UrOptions : UrConfig {
  double control_period_s = 0.008;
};

// The controller's state as the output recipe brings it (joints rad, TCP pose as UR's pose
// vector, TCP force the external wrench on the TCP in the base frame).
struct UrState {
  double timestamp_s = 0.0;
  Eigen::Matrix<double, 6, 1> q, qd, target_q, tcp_pose, tcp_force, tcp_offset;
  std::int32_t robot_mode = 0, safety_mode = 0;
  std::uint32_t runtime_state = 0, robot_status_bits = 0;
  double speed_scaling = 0.0;
  std::int32_t program_status = 0, watchdog_echo = 0;
  Eigen::Isometry3d X_base_tool0 = Eigen::Isometry3d::Identity();  // flange (TCP offset removed)
};

class UrConnection {
 public:
  UrConnection(std::string device_name, UrOptions options, std::shared_ptr<PacketSignal> signal);
  ~UrConnection();

  // Readiness checks, RTDE setup, the control program running: Result::ok or why not (nothing
  // moves on failure). Idempotent while open.
  Result open();
  void close();
  bool is_open() const { return open_; }

  // The newest state; its sequence number (0: none yet).
  std::uint64_t latest(UrState& out) const { return state_.load(out); }
  double seconds_since_update() const { return state_.age_s(); }
  // A fault seen by the receive thread (link lost, protective stop ...), empty when none.
  std::string fault() const { return fault_.message(); }
  // That fault as `device`'s error (Result::ok while none): how the arm and the tool force
  // sensor report it.
  Result fault_as(const std::string& device) const { return fault_.device_error(device, "ur"); }
  // One command for the control program this cycle (args as its registers, q or qd first).
  bool send_command(protocols::urscript::Command command, const Eigen::VectorXd& joints,
                    double arg6 = 0.0);
  const protocols::rtde::ControllerVersion& version() const { return version_; }
  bool e_series() const { return version_.major >= 5; }
  const UrOptions& options() const { return options_; }
  // RTDE's output frequency: the loop's rate.
  double rate_hz() const { return 1.0 / options_.control_period_s; }

 private:
  void check_ready();  // throws UrError
  void start_program();
  void receive_loop();
  std::string describe_state_fault(const UrState& s) const;

  std::string name_;
  UrOptions options_;
  std::shared_ptr<PacketSignal> signal_;
  RtdeClient rtde_;
  DashboardClient dashboard_;
  protocols::rtde::ControllerVersion version_;
  protocols::rtde::Recipe outputs_, inputs_;
  LatestValue<UrState> state_;
  std::atomic<std::int32_t> counter_{0};
  std::atomic<bool> open_{false}, receiving_{false}, program_seen_{false};
  LinkFault fault_;
  std::thread receiver_;
};

}  // namespace testbed::hal::ur
