#include "hal/ur/ur_connection.h"

#include <fmt/format.h>

#include <cmath>

#include "protocols/dashboard/modes.h"
#include "protocols/dashboard/replies.h"

namespace testbed::hal::ur {

namespace rtde = protocols::rtde;
namespace urs = protocols::urscript;
namespace dash = protocols::dashboard;
using std::chrono::milliseconds;

namespace {

const std::vector<std::string>& output_names() {
  static const std::vector<std::string> names = {
      "timestamp",
      "actual_q",
      "actual_qd",
      "target_q",
      "actual_TCP_pose",
      "actual_TCP_force",
      "tcp_offset",
      "robot_mode",
      "safety_mode",
      "runtime_state",
      "robot_status_bits",
      "speed_scaling",
      fmt::format("output_int_register_{}", urs::kStatusRegister),
      fmt::format("output_int_register_{}", urs::kWatchdogEchoRegister)};
  return names;
}

std::vector<std::string> input_names() {
  std::vector<std::string> names = {fmt::format("input_int_register_{}", urs::kCommandRegister),
                                    fmt::format("input_int_register_{}", urs::kWatchdogRegister)};
  for (int i = 0; i < 9; ++i) {
    names.push_back(fmt::format("input_double_register_{}", urs::kFirstArgumentRegister + i));
  }
  return names;
}

Eigen::Matrix<double, 6, 1> vec6(const rtde::Value& v) {
  const auto& a = std::get<rtde::Vector6d>(v);
  return Eigen::Map<const Eigen::Matrix<double, 6, 1>>(a.data());
}

// UR's pose vector (position, rotation vector) as a transform.
Eigen::Isometry3d pose(const Eigen::Matrix<double, 6, 1>& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d r = p.tail<3>();
  const double angle = r.norm();
  if (angle > 1e-12) X.linear() = Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
  X.translation() = p.head<3>();
  return X;
}

UrState to_state(const std::vector<rtde::Value>& v) {
  UrState s;
  s.timestamp_s = std::get<double>(v[0]);
  s.q = vec6(v[1]);
  s.qd = vec6(v[2]);
  s.target_q = vec6(v[3]);
  s.tcp_pose = vec6(v[4]);
  s.tcp_force = vec6(v[5]);
  s.tcp_offset = vec6(v[6]);
  s.robot_mode = std::get<std::int32_t>(v[7]);
  s.safety_mode = std::get<std::int32_t>(v[8]);
  s.runtime_state = std::get<std::uint32_t>(v[9]);
  s.robot_status_bits = std::get<std::uint32_t>(v[10]);
  s.speed_scaling = std::get<double>(v[11]);
  s.program_status = std::get<std::int32_t>(v[12]);
  s.watchdog_echo = std::get<std::int32_t>(v[13]);
  // The TCP pose includes the TCP offset set on the pendant: take it off to get the flange.
  s.X_base_tool0 = pose(s.tcp_pose) * pose(s.tcp_offset).inverse();
  return s;
}

std::string what_to_do(dash::SafetyStatus s) {
  switch (s) {
    case dash::SafetyStatus::PROTECTIVE_STOP:
      return "protective stop: find what the arm hit, then unlock it on the pendant (or "
             "dashboard 'unlock protective stop')";
    case dash::SafetyStatus::ROBOT_EMERGENCY_STOP:
    case dash::SafetyStatus::SYSTEM_EMERGENCY_STOP:
      return "emergency stop pressed: release the e-stop button, then power on again";
    case dash::SafetyStatus::SAFEGUARD_STOP:
    case dash::SafetyStatus::AUTOMATIC_MODE_SAFEGUARD_STOP:
      return "safeguard stop: a safety input (light curtain, door) is open";
    case dash::SafetyStatus::VIOLATION:
    case dash::SafetyStatus::FAULT:
      return "safety system fault or violation: see the pendant's log and restart safety";
    default:
      return std::string("safety status ") + std::string(dash::to_string(s));
  }
}

}  // namespace

UrConnection::UrConnection(std::string device_name, UrOptions options,
                           std::shared_ptr<PacketSignal> signal)
    : name_(std::move(device_name)), options_(std::move(options)), signal_(std::move(signal)) {}

UrConnection::~UrConnection() { close(); }

Result UrConnection::open() {
  if (open_) return Result::ok();
  const milliseconds timeout(static_cast<long>(options_.connect_timeout_s * 1000));
  try {
    rtde_.connect(options_.host, static_cast<std::uint16_t>(options_.rtde_port), timeout);
    version_ = rtde_.controller_version();
    const double max_hz = e_series() ? 500.0 : 125.0;
    if (rate_hz() > max_hz + 1e-9) {
      throw UrError(fmt::format(
          "control.rate_hz {} Hz is above this controller's maximum RTDE rate {} Hz ({} {}.{})",
          rate_hz(), max_hz, e_series() ? "e-Series" : "CB3", version_.major, version_.minor));
    }
    dashboard_.connect(options_.host, static_cast<std::uint16_t>(options_.dashboard_port), timeout);
    check_ready();
    outputs_ = rtde_.setup_outputs(output_names(), rate_hz());
    inputs_ = rtde_.setup_inputs(input_names());
    rtde_.start();
    receiving_ = true;
    receiver_ = std::thread([this] { receive_loop(); });
    start_program();
  } catch (const UrError& e) {
    close();
    return link_error(name_, "ur", e.what());
  }
  open_ = true;
  return Result::ok();
}

void UrConnection::check_ready() {
  const auto ask = [this](const std::string& line) { return dashboard_.command(line); };
  if (e_series()) {
    const std::string reply = ask("is in remote control");
    const auto remote = dash::parse_remote_control_reply(reply);
    if (!remote) throw UrError(fmt::format("dashboard: unexpected reply '{}'", reply));
    if (!*remote) {
      throw UrError(
          "not in remote control: switch the pendant to Remote Control (top right), then run "
          "again");
    }
  }
  {
    const std::string reply = ask(e_series() ? "safetystatus" : "safetymode");
    const auto safety =
        e_series() ? dash::parse_safetystatus_reply(reply) : dash::parse_safetymode_reply(reply);
    if (!safety) throw UrError(fmt::format("dashboard: unexpected reply '{}'", reply));
    if (*safety != dash::SafetyStatus::NORMAL && *safety != dash::SafetyStatus::REDUCED) {
      throw UrError(what_to_do(*safety));
    }
  }
  // Power and brakes: a bounded wait through the robot modes when we may power on.
  for (int attempt = 0; attempt < 200; ++attempt) {
    const std::string reply = ask("robotmode");
    const auto mode = dash::parse_robotmode_reply(reply);
    if (!mode) throw UrError(fmt::format("dashboard: unexpected reply '{}'", reply));
    if (*mode == dash::RobotMode::RUNNING) return;
    if (!options_.power_on) {
      throw UrError(fmt::format(
          "robot mode {}: the arm is not powered with brakes released; power it on and release "
          "the brakes on the pendant, or set devices.arm.ur.power_on: true",
          dash::to_string(*mode)));
    }
    if (*mode == dash::RobotMode::POWER_OFF) {
      const std::string r = ask("power on");
      if (!dash::is_success_reply(dash::ActionCommand::power_on, r)) {
        throw UrError(fmt::format("power on refused: '{}'", r));
      }
    } else if (*mode == dash::RobotMode::IDLE) {
      const std::string r = ask("brake release");
      if (!dash::is_success_reply(dash::ActionCommand::brake_release, r)) {
        throw UrError(fmt::format("brake release refused: '{}'", r));
      }
    }
    std::this_thread::sleep_for(milliseconds(50));
  }
  throw UrError("the arm did not reach RUNNING within 10 s of power on and brake release");
}

void UrConnection::start_program() {
  // The program starts holding: command idle, the counter moving.
  UrState s;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(options_.connect_timeout_s);
  while (state_.load(s) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      throw UrError("no RTDE state within the connect timeout after start");
    }
    std::this_thread::sleep_for(milliseconds(2));
  }
  send_command(urs::Command::idle, s.q);
  const std::string script = urs::control_program({options_.robot_watchdog_s, 4.0});
  try {
    net::TcpStream port =
        net::TcpStream::connect(options_.host, static_cast<std::uint16_t>(options_.script_port),
                                milliseconds(static_cast<long>(options_.connect_timeout_s * 1000)));
    if (port.write_all(script, milliseconds(1000)) != net::IoStatus::ok) {
      throw UrError("could not send the control program");
    }
    // The controller takes a script when the sender pauses or hangs up.
    port.close();
  } catch (const net::NetError& e) {
    throw UrError(fmt::format("script port {}", e.what()));
  }
  // Ready when the program reports it, the counter moving meanwhile.
  for (int i = 0; i < 100000; ++i) {
    if (std::chrono::steady_clock::now() > deadline + std::chrono::seconds(2)) break;
    std::this_thread::sleep_for(milliseconds(2));
    state_.load(s);
    send_command(urs::Command::idle, s.q);
    if (s.program_status == static_cast<int>(urs::Status::ready) && s.runtime_state == 2) {
      program_seen_ = true;
      return;
    }
    if (const std::string f = fault(); !f.empty()) throw UrError(f);
  }
  throw UrError(fmt::format(
      "the control program did not start on the robot (program status {}, runtime state {}); "
      "the controller said: {}",
      s.program_status, s.runtime_state, fmt::join(rtde_.take_messages(), "; ")));
}

std::string UrConnection::describe_state_fault(const UrState& s) const {
  const auto safety = static_cast<dash::SafetyStatus>(s.safety_mode);
  if (safety != dash::SafetyStatus::NORMAL && safety != dash::SafetyStatus::REDUCED) {
    return "the robot stopped: " + what_to_do(safety);
  }
  if (s.robot_mode != static_cast<int>(dash::RobotMode::RUNNING)) {
    return fmt::format("the robot left RUNNING (robot mode {}): powered off or brakes engaged",
                       dash::to_string(static_cast<dash::RobotMode>(s.robot_mode)));
  }
  if (program_seen_ && s.program_status == static_cast<int>(urs::Status::watchdog)) {
    return "the robot's watchdog stopped the control program: it heard nothing from the PC for "
           "longer than devices.arm.ur.robot_watchdog_s";
  }
  if (program_seen_ && s.runtime_state != 2) {
    return "the control program stopped on the robot (stopped from the pendant or the "
           "dashboard, or a script error)";
  }
  return {};
}

void UrConnection::receive_loop() {
  for (long i = 0; receiving_; ++i) {
    try {
      const auto p = rtde_.receive(milliseconds(100));
      if (!p) continue;
      if (p->type == rtde::PackageType::text_message) continue;
      if (p->type != rtde::PackageType::data_package) continue;
      const UrState s =
          to_state(rtde::parse_data(outputs_, p->payload, rtde_.protocol_version() >= 2));
      if (const std::string f = describe_state_fault(s); !f.empty()) fault_.set(f);
      state_.store(s);
      if (signal_) signal_->notify();
    } catch (const RtdeMalformedError& e) {
      fault_.set(fmt::format("the controller sent a malformed RTDE package: {}", e.what()));
      break;
    } catch (const UrError& e) {
      if (receiving_) fault_.set(fmt::format("connection to the robot lost: {}", e.what()));
      break;
    } catch (const rtde::WireError& e) {
      fault_.set(fmt::format("the controller sent malformed RTDE data: {}", e.what()));
      break;
    }
  }
  // Wakes the loop's clock once more so it reads the fault and names it: without this the
  // clock's watchdog fires first and reports the robot as gone quiet, whatever the cause.
  if (signal_ && !fault().empty()) signal_->notify();
}

bool UrConnection::send_command(urs::Command command, const Eigen::VectorXd& joints, double arg6) {
  std::vector<rtde::Value> v;
  v.reserve(11);
  v.emplace_back(static_cast<std::int32_t>(command));
  v.emplace_back(counter_.fetch_add(1) + 1);
  for (int i = 0; i < 6; ++i) v.emplace_back(i < joints.size() ? joints[i] : 0.0);
  v.emplace_back(command == urs::Command::servoj ? options_.control_period_s : arg6);
  v.emplace_back(options_.servoj_lookahead_s);
  v.emplace_back(options_.servoj_gain);
  return rtde_.send_inputs(inputs_, v);
}

void UrConnection::close() {
  const bool was_open = open_.exchange(false);
  if (was_open && dashboard_.connected()) {
    // Ends the control program (the arm stops with it); best effort on a link that may be gone.
    try {
      dashboard_.command("stop");
    } catch (const UrError&) {
    }
  }
  receiving_ = false;
  rtde_.shutdown();
  if (receiver_.joinable()) receiver_.join();
  // What the controller said over RTDE (its text messages), for the run's output.
  for (const std::string& m : rtde_.take_messages()) {
    fmt::print(stderr, "{} (ur): controller message: {}\n", name_, m);
  }
  rtde_.close();
  dashboard_.close();
}

}  // namespace testbed::hal::ur
