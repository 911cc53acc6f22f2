#pragma once
// One ABB IRC5 as the `abb` backend sees it: Robot Web Services (readiness, motors, the RAPID
// program and its variables) and EGM in joint mode (the controller sends EgmRobot every sample
// period to this PC's UDP port; each is answered with an EgmSensor carrying the newest joint
// targets, degrees, and speed references). Shared by the arm and the force devices of a rig;
// its receive thread stores each state and notifies the loop's clock, so EGM's packets pace the
// loop.
//
// Readiness before anything moves, as a person at the FlexPendant would check: RWS answers and
// takes the credentials, the controller is in AUTO (RWS may start RAPID only then), RAPID is not
// already running, no emergency or guard stop, the motors are on (switched on through RWS when
// off), the project's RAPID module is loaded in the task; then its variables are set (sample
// rate from the control rate, communication timeout), the program pointer reset and RAPID
// started, and the first EgmRobot must come within the connect timeout. Each failure says what
// is wrong and what to do; nothing moves on failure.
//
// Faults while running (the loop stops, exit 4, the cause in the message): no EgmRobot for
// egm_watchdog_s, motors off, the RAPID program stopped, EGM's motion interface in error or
// stopped, datagrams on the port that are not EgmRobot messages.
#include <Eigen/Geometry>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "hal/abb/abb_config.h"
#include "hal/abb/rws_client.h"
#include "hal/latest_value.h"
#include "hal/link_fault.h"
#include "hal/realtime_clock.h"
#include "hal/result.h"
#include "net/udp.h"
#include "protocols/egm/egm_codec.h"

namespace testbed::hal::abb {

// The connection's options: the scenario's section (devices.arm.abb), the loop's period (EGM's
// sample period, hal/abb/egm_sample_period.h) and the arm's kinematics.
struct AbbOptions : AbbConfig {
  double control_period_s = 0.004;
  // Flange pose from the joints, when the robot sends no Cartesian feedback.
  std::function<Eigen::Isometry3d(const Eigen::VectorXd&)> flange_pose;
};

// The controller's state as EgmRobot brings it, SI units (joints rad, the flange pose in the
// base frame: the RAPID module runs EGM with tool0 and wobj0).
struct AbbState {
  double t_s = 0.0;  // the controller's time stamp (header.tm)
  std::uint32_t seqno = 0;
  Eigen::Matrix<double, 6, 1> q = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> qd = Eigen::Matrix<double, 6, 1>::Zero();  // from successive q
  Eigen::Isometry3d X_base_tool0 = Eigen::Isometry3d::Identity();
  protocols::egm::MotorState motor_state = protocols::egm::MotorState::undefined;
  protocols::egm::MciState mci_state = protocols::egm::MciState::undefined;
  protocols::egm::RapidState rapid_state = protocols::egm::RapidState::undefined;
  bool convergence_met = false;
  bool force_active = false, has_force = false;
  Eigen::Matrix<double, 6, 1> force = Eigen::Matrix<double, 6, 1>::Zero();  // N, N m
};

class AbbConnection {
 public:
  AbbConnection(std::string device_name, AbbOptions options, std::shared_ptr<PacketSignal> signal);
  ~AbbConnection();

  // Readiness checks, RAPID started, EGM streaming: Result::ok or why not. Idempotent.
  Result open();
  // A hold at the last measured joints, RAPID stopped through RWS, the session ended.
  void close();
  bool is_open() const { return open_; }

  std::uint64_t latest(AbbState& out) const { return state_.load(out); }
  double seconds_since_update() const { return state_.age_s(); }
  // A fault seen by the receive thread (no EgmRobot, motors off, RAPID stopped ...), empty when
  // none.
  std::string fault() const { return fault_.message(); }
  // That fault as `device`'s error (Result::ok while none): how the arm and the force sensor
  // report it.
  Result fault_as(const std::string& device) const { return fault_.device_error(device, "abb"); }

  // The joint targets for the robot: sent at once to the robot's last address (the loop calls
  // it right after the EgmRobot it answers). False when the datagram could not be sent.
  bool send_target(const Eigen::VectorXd& q_rad, const Eigen::VectorXd& qd_rad_s);
  // While the loop is not running (before activation, after deactivation) the receive thread
  // answers every EgmRobot itself with the last target (a hold).
  void set_loop_answers(bool on) { loop_answers_ = on; }
  const AbbOptions& options() const { return options_; }
  long datagrams_refused() const { return refused_.load(); }

 private:
  void check_ready();  // throws AbbError
  void start_rapid();  // throws AbbError
  void receive_loop();
  void on_robot(const protocols::egm::RobotMessage& m, const net::UdpEndpoint& from);
  bool send_locked(const protocols::egm::Joints& q, const protocols::egm::Joints& qd);
  std::string describe(const AbbState& s);

  std::string name_;
  AbbOptions options_;
  std::shared_ptr<PacketSignal> signal_;
  std::unique_ptr<RwsClient> rws_;
  net::UdpSocket socket_;
  net::UdpEndpoint robot_address_;
  LatestValue<AbbState> state_;

  std::mutex send_mutex_;  // the peer, the sequence number, the last target
  net::UdpEndpoint peer_;
  bool have_peer_ = false;
  std::uint32_t seqno_ = 0;
  protocols::egm::Joints target_q_{}, target_qd_{};
  bool have_target_ = false;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();

  std::atomic<bool> open_{false}, receiving_{false}, loop_answers_{false};
  std::atomic<bool> running_seen_{false}, mci_running_seen_{false}, rapid_started_{false};
  std::atomic<long> refused_{0}, foreign_{0}, answered_{0}, stale_{0};
  LinkFault fault_;
  std::thread receiver_;
};

}  // namespace testbed::hal::abb
