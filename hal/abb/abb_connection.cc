#include "hal/abb/abb_connection.h"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "hal/abb/egm_sample_period.h"
#include "protocols/egm/testbed_rapid.h"

namespace testbed::hal::abb {

namespace egm = protocols::egm;
namespace rws = protocols::rws;
using std::chrono::milliseconds;
using SteadyClock = std::chrono::steady_clock;

namespace {

constexpr int kBadDatagramsInARow = 3;

milliseconds ms(double s) { return milliseconds(static_cast<long>(std::lround(s * 1000.0))); }

std::string what_to_do(rws::ControllerState s) {
  switch (s) {
    case rws::ControllerState::emergencystop:
      return "emergency stop: release the e-stop button, then reset it (motors on button)";
    case rws::ControllerState::emergencystopreset:
      return "emergency stop reset pending: press the motors-on button on the cabinet";
    case rws::ControllerState::guardstop:
      return "guard stop: a safety input (door, light curtain, enabling device) is open";
    case rws::ControllerState::sysfail:
      return "system failure: see the controller's event log and restart it";
    case rws::ControllerState::init:
      return "the controller is still starting";
    default:
      return std::string("controller state ") + rws::to_string(s);
  }
}

Eigen::Isometry3d pose(const std::array<double, 3>& p, const std::array<double, 4>& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
  if (quat.norm() > 1e-9) X.linear() = quat.normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return X;
}

}  // namespace

AbbConnection::AbbConnection(std::string device_name, AbbOptions options,
                             std::shared_ptr<PacketSignal> signal)
    : name_(std::move(device_name)), options_(std::move(options)), signal_(std::move(signal)) {}

AbbConnection::~AbbConnection() { close(); }

Result AbbConnection::open() {
  if (open_) return Result::ok();
  try {
    if (!egm_sample_ms(options_.control_period_s)) {
      throw AbbError(fmt::format(
          "control.rate_hz {} Hz is not an EGM sample rate (1000 / rate ms must be a multiple "
          "of {} ms: 250, 125, 83.33, 62.5, 50 Hz ...)",
          1.0 / options_.control_period_s, egm::kMotionCycleMs));
    }
    try {
      robot_address_ = net::resolve_udp(options_.host, options_.egm_port);
      // Loopback (testbed virtual abb) stays on loopback; a real robot reaches any address.
      socket_ = net::UdpSocket::bind(net::is_loopback(options_.host) ? "127.0.0.1" : "0.0.0.0",
                                     options_.egm_port);
    } catch (const net::NetError& e) {
      throw AbbError(
          fmt::format("EGM's UDP port {} on this PC: {} (is another EGM program "
                      "running? devices.arm.abb.egm_port)",
                      options_.egm_port, e.what()));
    }
    rws_ = std::make_unique<RwsClient>(options_.host, options_.rws_port, options_.user,
                                       options_.password, ms(options_.connect_timeout_s));
    check_ready();
    receiving_ = true;
    receiver_ = std::thread([this] { receive_loop(); });
    start_rapid();
  } catch (const AbbError& e) {
    close();
    return link_error(name_, "abb", e.what());
  }
  open_ = true;
  return Result::ok();
}

void AbbConnection::check_ready() {
  const rws::OperationMode mode = rws_->operation_mode();
  if (mode != rws::OperationMode::automatic) {
    throw AbbError(fmt::format(
        "the controller is in {} mode: RWS starts RAPID only in AUTO; turn the mode key to AUTO "
        "and confirm on the FlexPendant",
        rws::to_string(mode)));
  }
  if (rws_->execution_state() == rws::ExecutionState::running) {
    throw AbbError(
        "RAPID is already running on the controller: stop it on the FlexPendant (or another "
        "RWS client holds it), then run again");
  }
  rws::ControllerState state = rws_->controller_state();
  if (state == rws::ControllerState::motoroff) {
    rws_->call(rws::set_motors(true), 204);
    const auto deadline = SteadyClock::now() + ms(options_.connect_timeout_s);
    while ((state = rws_->controller_state()) != rws::ControllerState::motoron) {
      if (state != rws::ControllerState::motoroff || SteadyClock::now() > deadline) break;
      std::this_thread::sleep_for(milliseconds(50));
    }
  }
  if (state != rws::ControllerState::motoron) {
    throw AbbError(
        fmt::format("motors are not on ({}): {}", rws::to_string(state), what_to_do(state)));
  }
  // The module is there when its variable is.
  const rws::Request probe =
      rws::get_rapid_variable(options_.rapid_task, options_.rapid_module, egm::kSampleRateVariable);
  if (const RwsReply r = rws_->call_any(probe); r.status != 200) {
    const std::string said = rws::parse_error_message(r.body);
    throw AbbError(fmt::format(
        "the RAPID module {} is not loaded in task {} (reading {} answered HTTP {}{}): load "
        "hal/abb/rapid/TestbedEGM.mod into the task (docs/abb.md, Run on a real IRB120), or set "
        "devices.arm.abb.rapid_task / rapid_module",
        options_.rapid_module, options_.rapid_task, egm::kSampleRateVariable, r.status,
        said.empty() ? "" : ": " + said));
  }
  const auto set = [this](const char* variable, const std::string& value) {
    rws_->call(rws::set_rapid_variable(options_.rapid_task, options_.rapid_module, variable, value),
               204);
  };
  set(egm::kSampleRateVariable,
      fmt::format("{}", egm_sample_ms(options_.control_period_s).value_or(0)));
  set(egm::kCommTimeoutVariable, fmt::format("{}", options_.comm_timeout_s));
}

void AbbConnection::start_rapid() {
  rws_->call(rws::reset_program_pointer(), 204);
  rapid_started_ = true;
  rws_->call(rws::start_rapid(), 204);
  const auto deadline = SteadyClock::now() + ms(options_.connect_timeout_s);
  for (;;) {
    if (const std::string f = fault(); !f.empty()) throw AbbError(f);
    AbbState s;
    if (state_.load(s) > 0 && s.rapid_state == egm::RapidState::running &&
        s.mci_state == egm::MciState::running) {
      running_seen_ = true;
      mci_running_seen_ = true;
      return;
    }
    if (SteadyClock::now() > deadline) break;
    std::this_thread::sleep_for(milliseconds(2));
  }
  std::string got;
  AbbState s;
  if (state_.load(s) == 0) {
    got = fmt::format("no EgmRobot came to UDP port {}", options_.egm_port);
    if (foreign_ > 0)
      got += fmt::format(" ({} datagrams came from other addresses)", foreign_.load());
  } else {
    got = fmt::format("EGM reports {} and {}", egm::to_string(s.rapid_state),
                      egm::to_string(s.mci_state));
  }
  std::string rapid = "?";
  try {
    rapid = rws::to_string(rws_->execution_state());
  } catch (const AbbError&) {
  }
  throw AbbError(fmt::format(
      "{} within {} s of starting RAPID (RAPID {}): check the UdpUc device (Communication > "
      "Transmission Protocol: remote address = this PC, remote port {}), the PC's firewall for "
      "UDP {}, and the controller's event log",
      got, options_.connect_timeout_s, rapid, options_.egm_port, options_.egm_port));
}

std::string AbbConnection::describe(const AbbState& s) {
  if (s.motor_state == egm::MotorState::off) {
    return "the robot's motors went off (EGM motorState MOTORS_OFF): an emergency or guard "
           "stop, the enabling device, or motors off from the FlexPendant";
  }
  if (s.mci_state == egm::MciState::error) {
    return "EGM's motion control is in error on the robot (mciState MCI_ERROR): see the "
           "controller's event log";
  }
  if (running_seen_ && s.rapid_state == egm::RapidState::stopped) {
    return "the RAPID program stopped on the controller (EGM rapidExecState RAPID_STOPPED): "
           "stopped from the FlexPendant, or EGM's communication timeout (error 41822: the "
           "robot heard no EgmSensor for devices.arm.abb.comm_timeout_s)";
  }
  if (mci_running_seen_ && s.mci_state == egm::MciState::stopped) {
    return "EGM stopped on the robot (mciState MCI_STOPPED) while the loop ran";
  }
  return {};
}

void AbbConnection::on_robot(const egm::RobotMessage& m, const net::UdpEndpoint& from) {
  AbbState previous;
  const bool had = state_.load(previous) > 0;
  if (had) {
    // A datagram overtaken on the way (UDP does not keep order) is older than the state the
    // loop has: dropped. A big step back is a robot that restarted its count: taken.
    const auto step = static_cast<std::int32_t>(m.seqno - previous.seqno);
    if (step <= 0 && step > -1000) {
      ++stale_;
      return;
    }
  }
  AbbState s;
  s.t_s = m.tm_ms * 1e-3;
  s.seqno = m.seqno;
  for (int i = 0; i < 6; ++i) s.q[i] = m.q_rad[i];
  const double dt = had ? s.t_s - previous.t_s : 0.0;
  s.qd = (had && dt > 1e-6 && dt < 1.0) ? Eigen::Matrix<double, 6, 1>((s.q - previous.q) / dt)
                                        : previous.qd;
  if (m.tcp_position_m && m.tcp_quaternion) {
    s.X_base_tool0 = pose(*m.tcp_position_m, *m.tcp_quaternion);
  } else if (options_.flange_pose) {
    s.X_base_tool0 = options_.flange_pose(Eigen::VectorXd(s.q));
  }
  s.motor_state = m.motor_state;
  s.mci_state = m.mci_state;
  s.rapid_state = m.rapid_state;
  s.convergence_met = m.convergence_met;
  s.force_active = m.force_active;
  s.has_force = m.force.has_value();
  if (m.force) {
    for (int i = 0; i < 6; ++i) s.force[i] = (*m.force)[i];
  }
  if (open_) {
    if (const std::string f = describe(s); !f.empty()) fault_.set(f);
  }
  {
    std::lock_guard<std::mutex> lock(send_mutex_);
    peer_ = from;
    have_peer_ = true;
    if (!have_target_) {
      for (int i = 0; i < 6; ++i) target_q_[i] = m.q_rad[i];
      target_qd_.fill(0.0);
      have_target_ = true;
    }
  }
  state_.store(s);
  if (signal_) signal_->notify();
  if (!loop_answers_) {
    std::lock_guard<std::mutex> lock(send_mutex_);
    send_locked(target_q_, target_qd_);
  }
}

void AbbConnection::receive_loop() {
  std::array<std::uint8_t, 2048> buffer{};
  int bad_in_row = 0;
  while (receiving_) {
    std::size_t got = 0;
    net::UdpEndpoint from;
    bool truncated = false;
    const net::IoStatus status =
        socket_.receive(buffer.data(), buffer.size(), got, from, milliseconds(50), &truncated);
    if (status == net::IoStatus::timeout) {
      if (open_ && state_.age_s() > options_.egm_watchdog_s) {
        fault_.set(
            fmt::format("no EgmRobot from the robot for {:.0f} ms (devices.arm.abb."
                        "egm_watchdog_s {} s): the controller went quiet",
                        state_.age_s() * 1e3, options_.egm_watchdog_s));
      }
      continue;
    }
    if (status != net::IoStatus::ok) break;
    const bool from_robot = net::is_loopback(options_.host)
                                ? (from.address >> 24) == 127
                                : from.address == robot_address_.address;
    if (!from_robot) {
      ++foreign_;
      continue;
    }
    try {
      if (truncated) {
        throw egm::EgmError(fmt::format("a datagram of more than {} bytes", buffer.size()));
      }
      const egm::RobotMessage m =
          egm::decode_robot(egm::ByteSpan(buffer.data(), std::min(got, buffer.size())));
      bad_in_row = 0;
      on_robot(m, from);
    } catch (const egm::EgmError& e) {
      ++refused_;
      if (++bad_in_row >= kBadDatagramsInARow) {
        fault_.set(fmt::format(
            "the EGM peer at {} sends datagrams that are not EgmRobot messages ({} in a row, "
            "the last: {}): is another program sending to UDP port {}?",
            from.to_string(), bad_in_row, e.what(), options_.egm_port));
      }
    }
  }
}

bool AbbConnection::send_locked(const egm::Joints& q, const egm::Joints& qd) {
  if (!have_peer_) return false;
  egm::SensorMessage m;
  m.seqno = ++seqno_;
  m.tm_ms = static_cast<std::uint32_t>(
      std::chrono::duration_cast<milliseconds>(SteadyClock::now() - t0_).count());
  m.q_rad = q;
  m.qd_rad_s = qd;
  try {
    const egm::Bytes bytes = egm::encode(m);
    ++answered_;
    return socket_.send_to(peer_, bytes.data(), bytes.size());
  } catch (const egm::EgmError&) {
    return false;
  }
}

bool AbbConnection::send_target(const Eigen::VectorXd& q_rad, const Eigen::VectorXd& qd_rad_s) {
  std::lock_guard<std::mutex> lock(send_mutex_);
  for (int i = 0; i < 6; ++i) {
    target_q_[i] = i < q_rad.size() ? q_rad[i] : 0.0;
    target_qd_[i] = i < qd_rad_s.size() ? qd_rad_s[i] : 0.0;
  }
  have_target_ = true;
  return send_locked(target_q_, target_qd_);
}

void AbbConnection::close() {
  const bool was_open = open_.exchange(false);
  if (was_open) {
    // The hold: the last measured joints, zero speed, answered to the next EgmRobot messages
    // by the receive thread (a datagram can be lost: a few of them), then RAPID stopped.
    AbbState s;
    state_.load(s);
    {
      std::lock_guard<std::mutex> lock(send_mutex_);
      for (int i = 0; i < 6; ++i) target_q_[i] = s.q[i];
      target_qd_.fill(0.0);
      have_target_ = true;
      send_locked(target_q_, target_qd_);
    }
    loop_answers_ = false;
    const long answered = answered_.load();
    const auto deadline = SteadyClock::now() + milliseconds(200);
    while (answered_.load() < answered + 3 && SteadyClock::now() < deadline && fault().empty()) {
      std::this_thread::sleep_for(milliseconds(2));
    }
  }
  if (rws_ && (was_open || rapid_started_)) {
    try {
      rws_->call(rws::stop_rapid(), 204);
    } catch (const AbbError& e) {
      fmt::print(stderr, "{} (abb): RAPID not stopped through RWS: {}\n", name_, e.what());
      rws_.reset();  // no second wait on a controller that did not answer
    }
  }
  rapid_started_ = false;
  if (rws_) rws_->logout();
  receiving_ = false;
  socket_.shutdown();
  if (receiver_.joinable()) receiver_.join();
  socket_.close();
  if (refused_ > 0 || foreign_ > 0 || stale_ > 0) {
    fmt::print(stderr,
               "{} (abb): EGM datagrams: {} refused, {} from other addresses ignored, {} out of "
               "order dropped\n",
               name_, refused_.load(), foreign_.load(), stale_.load());
  }
  rws_.reset();
}

}  // namespace testbed::hal::abb
