#include "virtual/abb/virtual_abb_controller.h"

#include <fmt/format.h>
#include <httplib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <fstream>
#include <numbers>

#include "outputs/async_csv_writer.h"
#include "protocols/egm/testbed_rapid.h"
#include "virtual/cycle_pacer.h"

namespace testbed::virtual_peer::abb {

namespace egm = protocols::egm;
using SteadyClock = std::chrono::steady_clock;

namespace {

double number_or(const std::string& text, double fallback) {
  double v = 0.0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  return ec == std::errc() && p == text.data() + text.size() && std::isfinite(v) ? v : fallback;
}

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace

VirtualAbbController::VirtualAbbController(VirtualAbbOptions options, hal::sim::SimCellSpec cell)
    : options_(std::move(options)), rws_logic_(options_.user, options_.password, 7u) {
  cell.control_period_s = kMotionCycle_s;
  sim_ = std::make_unique<hal::sim::SimBackend>(cell);
  rws_state_.task = egm::kDefaultRapidTask;
  rws_state_.module = egm::kDefaultRapidModule;
  rws_state_.variables[egm::kSampleRateVariable] = fmt::format("{}", options_.sample_rate_ms);
  rws_state_.variables[egm::kCommTimeoutVariable] = fmt::format("{}", options_.comm_timeout_s);
  rws_state_.variables[egm::kConvergenceVariable] = fmt::format("{}", options_.convergence_deg);
  timed_faults_ = options_.faults;
  std::sort(timed_faults_.begin(), timed_faults_.end(),
            [](const FaultEvent& a, const FaultEvent& b) { return a.at_s < b.at_s; });
  if (!options_.out_dir.empty()) {
    std::filesystem::create_directories(options_.out_dir);
    std::vector<std::string> columns{"t"};
    for (int i = 0; i < 6; ++i) columns.push_back(fmt::format("q{}", i));
    for (int i = 0; i < 6; ++i) columns.push_back(fmt::format("q_set{}", i));
    for (const char* c : {"plate_force_true_N", "wrist_force_z_N", "motors_on", "rapid_running",
                          "egm_active", "convergence_met"}) {
      columns.emplace_back(c);
    }
    log_ = std::make_unique<outputs::AsyncCsvWriter>(options_.out_dir / "log.csv", columns, 1 << 16,
                                                     outputs::QueueFullPolicy::drop);
  }
}

VirtualAbbController::~VirtualAbbController() { stop(); }

double VirtualAbbController::now_s() const { return time_s_.load(); }

void VirtualAbbController::message(const std::string& line) {
  messages_.push_back(fmt::format("{:.3f} {}", now_s(), line));
}

std::vector<std::string> VirtualAbbController::messages() const {
  std::lock_guard<std::mutex> lock(state_mutex_);
  return messages_;
}

long VirtualAbbController::refused_logins() const {
  std::lock_guard<std::mutex> lock(state_mutex_);
  return rws_logic_.refused_logins();
}

void VirtualAbbController::start() {
  if (running_) return;
  rig_ = sim_->make_rig();
  if (hal::Result r = rig_->start(); !r) {
    throw std::runtime_error("virtual ABB: the simulated arm did not start: " + r.message);
  }
  pc_ = net::resolve_udp(options_.pc_host, options_.pc_port);
  egm_socket_ = net::UdpSocket::bind(options_.host, options_.egm_port);
  ports_.egm = egm_socket_.local_port();

  http_ = std::make_unique<httplib::Server>();
  http_->set_payload_max_length(rws::kMaxFormBytes);
  http_->set_read_timeout(5, 0);
  http_->set_write_timeout(5, 0);
  const auto serve = [this](const httplib::Request& req, httplib::Response& res) {
    const HttpRequest r{req.method, req.target, req.get_header_value("Authorization"),
                        req.get_header_value("Cookie"), req.body};
    HttpReply reply;
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      RwsEvent event = RwsEvent::none;
      std::vector<std::string> log;
      reply = rws_logic_.handle(r, rws_state_, event, log);
      for (const std::string& l : log) message(l);
      on_rws_event(event);
    }
    res.status = reply.status;
    for (const auto& [k, v] : reply.headers) res.headers.emplace(k, v);
    if (!reply.body.empty()) res.set_content(reply.body, reply.content_type.c_str());
  };
  http_->Get(".*", serve);
  http_->Post(".*", serve);
  if (options_.rws_port == 0) {
    const int port = http_->bind_to_any_port(options_.host.c_str());
    if (port <= 0) throw net::NetError(fmt::format("RWS {}: cannot listen", options_.host));
    ports_.rws = static_cast<std::uint16_t>(port);
  } else {
    if (!http_->bind_to_port(options_.host.c_str(), options_.rws_port)) {
      throw net::NetError(
          fmt::format("RWS {}:{}: cannot listen (in use, or a port below "
                      "1024 without root: --rws-port 0 picks a free one)",
                      options_.host, options_.rws_port));
    }
    ports_.rws = options_.rws_port;
  }
  running_ = true;
  http_thread_ = std::thread([this] { http_->listen_after_bind(); });
  egm_receiver_ = std::thread([this] { egm_receive_loop(); });
  physics_ = std::thread([this] { physics_loop(); });
}

void VirtualAbbController::stop() {
  if (stopped_ || !running_) return;
  stopped_ = true;
  running_ = false;
  if (http_) http_->stop();
  if (http_thread_.joinable()) http_thread_.join();
  egm_socket_.shutdown();
  if (egm_receiver_.joinable()) egm_receiver_.join();
  if (physics_.joinable()) physics_.join();
  egm_socket_.close();
  if (rig_) rig_->stop();
  write_outputs();
}

void VirtualAbbController::write_outputs() {
  log_.reset();  // flushes
  if (options_.out_dir.empty()) return;
  std::ofstream out(options_.out_dir / "controller_log.txt");
  std::lock_guard<std::mutex> lock(state_mutex_);
  for (const std::string& m : messages_) out << m << "\n";
}

void VirtualAbbController::start_egm(double t) {
  const auto var = [this](const char* name) { return rws_state_.variables[name]; };
  const double sample_ms = number_or(var(egm::kSampleRateVariable), -1.0);
  const long whole = std::lround(sample_ms);
  if (std::abs(sample_ms - static_cast<double>(whole)) > 1e-9 || whole < egm::kMotionCycleMs ||
      whole % egm::kMotionCycleMs != 0 || whole > 1000) {
    message(
        fmt::format("EGMActJoint: \\SampleRate {} ms is not a multiple of {} ms: RAPID "
                    "stopped",
                    var(egm::kSampleRateVariable), egm::kMotionCycleMs));
    rws_state_.exec = rws::ExecutionState::stopped;
    return;
  }
  sample_cycles_ = static_cast<int>(whole / egm::kMotionCycleMs);
  comm_timeout_s_ = std::clamp(number_or(var(egm::kCommTimeoutVariable), 1.0), 0.004, 600.0);
  convergence_rad_ = std::max(0.0, number_or(var(egm::kConvergenceVariable), 0.5)) / kDegPerRad;
  egm_active_ = true;
  egm_channel_ = true;
  rapid_started_s_ = t;
  egm_restart_ = true;
  {
    std::lock_guard<std::mutex> lock(target_mutex_);
    target_.reset();
    target_at_ = SteadyClock::now();
  }
  message(
      fmt::format("RAPID started: EGMSetupUC \\Joint, EGMActJoint \\SampleRate:={} "
                  "\\CommTimeout:={}, EGMRunJoint",
                  whole, comm_timeout_s_));
}

void VirtualAbbController::stop_rapid(const std::string& why) {
  if (rws_state_.exec == rws::ExecutionState::running || egm_active_) {
    message(fmt::format("RAPID stopped: {}", why));
  }
  rws_state_.exec = rws::ExecutionState::stopped;
  egm_active_ = false;
}

void VirtualAbbController::on_rws_event(RwsEvent e) {
  switch (e) {
    case RwsEvent::rapid_started:
      start_egm(now_s());
      break;
    case RwsEvent::rapid_stopped:
      stop_rapid("stop through RWS");
      break;
    case RwsEvent::motors_on:
      message("motors on (RWS)");
      break;
    case RwsEvent::motors_off:
      message("motors off (RWS)");
      stop_rapid("motors off");
      break;
    case RwsEvent::variable_set:
    case RwsEvent::pp_reset:
    case RwsEvent::none:
      break;
  }
}

void VirtualAbbController::apply_fault(const FaultEvent& f) {
  message(fmt::format("fault injected: {} {}", to_string(f.kind), f.argument));
  switch (f.kind) {
    case FaultKind::drop:
    case FaultKind::delay:
      packet_faults_.apply(f);
      break;
    case FaultKind::silence:
      silent_ = true;
      break;
    case FaultKind::motors_off:
      rws_state_.ctrl = rws::ControllerState::motoroff;
      message("motors off (emergency stop)");
      stop_rapid("motors off");
      break;
    case FaultKind::rapid_stop:
      stop_rapid("the stop button");
      break;
    case FaultKind::garbage:
      garbage_ = true;
      break;
  }
}

void VirtualAbbController::egm_receive_loop() {
  std::array<std::uint8_t, 2048> buffer{};
  long reported = 0;
  while (running_) {
    std::size_t got = 0;
    net::UdpEndpoint from;
    bool truncated = false;
    const net::IoStatus s = egm_socket_.receive(buffer.data(), buffer.size(), got, from,
                                                std::chrono::milliseconds(100), &truncated);
    if (s == net::IoStatus::timeout) continue;
    if (s != net::IoStatus::ok) break;
    try {
      if (truncated) throw egm::EgmError("datagram too long");
      egm::SensorMessage m = egm::decode_sensor(egm::ByteSpan(buffer.data(), got));
      ++egm_received_;
      std::lock_guard<std::mutex> lock(target_mutex_);
      target_ = m;
      ++target_count_;
      target_at_ = SteadyClock::now();
    } catch (const egm::EgmError& e) {
      ++egm_refused_;
      if (reported++ < 5) {
        std::lock_guard<std::mutex> lock(state_mutex_);
        message(fmt::format("EGM: datagram from {} refused: {}", from.to_string(), e.what()));
      }
    }
  }
}

void VirtualAbbController::physics_loop() {
  request_realtime_priority(60);
  CyclePacer pacer(kMotionCycle_s);
  hal::ArmState arm;
  rig_->arm().read(arm);
  const Eigen::VectorXd max_step = rig_->arm().info().max_joint_speed_rad_s * kMotionCycle_s;
  Eigen::VectorXd seg_start = arm.q_rad, seg_end = arm.q_rad, q_set = arm.q_rad;
  Eigen::VectorXd qd_ff = Eigen::VectorXd::Zero(6);
  std::uint64_t target_used = 0;
  int cycle_in_sample = 0;
  std::uint32_t seqno = 0;
  std::deque<std::pair<SteadyClock::time_point, egm::Bytes>> delayed;
  hal::ForceSensor* wrist = rig_->force_sensor("wrist");

  for (long k = 1; running_; ++k) {
    pacer.wait();
    bool motors_on = false, rapid_running = false, egm_active = false, channel = false;
    bool send_now = false, drop = false, garbage = false, silent = false;
    double delay_s = 0.0, convergence_rad = 0.0;
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      const double t = now_s();
      convergence_rad = convergence_rad_;
      while (egm_active_ && !timed_faults_.empty() &&
             t - rapid_started_s_ >= timed_faults_.front().at_s) {
        apply_fault(timed_faults_.front());
        timed_faults_.erase(timed_faults_.begin());
      }
      if (egm_restart_) {
        egm_restart_ = false;
        seg_start = seg_end = q_set = arm.q_rad;
        qd_ff.setZero();
        cycle_in_sample = 0;
        std::lock_guard<std::mutex> tl(target_mutex_);
        target_used = target_count_;
      }
      motors_on = rws_state_.ctrl == rws::ControllerState::motoron;
      if (egm_active_) {
        double silent_for_s = 0.0;
        {
          std::lock_guard<std::mutex> tl(target_mutex_);
          silent_for_s = std::chrono::duration<double>(SteadyClock::now() - target_at_).count();
        }
        if (silent_for_s > comm_timeout_s_) {
          message(
              fmt::format("41822 EGM: no data from the UdpUc device UCdevice for {:.3f} s "
                          "(\\CommTimeout {} s)",
                          silent_for_s, comm_timeout_s_));
          stop_rapid("EGM communication timeout");
        }
      }
      egm_active = egm_active_ && motors_on;
      rapid_running = rws_state_.exec == rws::ExecutionState::running;
      channel = egm_channel_;
      if (egm_active) {
        if (cycle_in_sample == 0) {
          // A new sample period: towards the newest target, from the last one.
          seg_start = seg_end;
          qd_ff.setZero();
          std::lock_guard<std::mutex> tl(target_mutex_);
          if (target_ && target_count_ != target_used) {
            target_used = target_count_;
            for (int i = 0; i < 6; ++i) seg_end[i] = target_->q_rad[i];
            if (target_->qd_rad_s) {
              for (int i = 0; i < 6; ++i) qd_ff[i] = (*target_->qd_rad_s)[i];
            }
          }
        }
        const double frac = static_cast<double>(cycle_in_sample + 1) / sample_cycles_;
        const Eigen::VectorXd wanted = seg_start + frac * (seg_end - seg_start);
        q_set += (wanted - q_set).cwiseMax(-max_step).cwiseMin(max_step);
      } else {
        // No EGM session (or motors off: the brakes hold the arm where it is).
        if (!motors_on) q_set = arm.q_rad;
        seg_start = seg_end = q_set;
        qd_ff.setZero();
      }
      cycle_in_sample = (cycle_in_sample + 1) % std::max(1, sample_cycles_);
      send_now = channel && cycle_in_sample == 0;
      if (send_now) {
        drop = packet_faults_.take_drop();
        delay_s = packet_faults_.take_delay_s();
        garbage = garbage_;
        silent = silent_;
      }
    }
    hal::ArmCommand command{q_set, egm_active ? qd_ff : Eigen::VectorXd::Zero(6)};
    if (hal::Result r = rig_->arm().write(command); !r) {
      std::lock_guard<std::mutex> lock(state_mutex_);
      message(fmt::format("the arm refused the set point: {}", r.message));
      stop_rapid("motion supervision");
      rig_->arm().deactivate();
      rig_->arm().activate();
    }
    if (hal::Result r = rig_->clock().wait_for_tick(); !r) {
      std::lock_guard<std::mutex> lock(state_mutex_);
      message("physics: " + r.message);
      break;
    }
    rig_->arm().read(arm);
    time_s_ = sim_->world().time_s();
    hal::ForceReading wrist_reading;
    if (wrist) wrist->read(wrist_reading);
    const double plate_true_N = sim_->true_plate_force_N();
    cycles_ = k;

    // EGM: one EgmRobot per sample period while the channel is open.
    const auto now = SteadyClock::now();
    while (!delayed.empty() && delayed.front().first <= now) {
      if (egm_socket_.send_to(pc_, delayed.front().second.data(), delayed.front().second.size())) {
        ++egm_sent_;
      }
      delayed.pop_front();
    }
    bool converged = false;
    if (egm_active) {
      converged = ((arm.q_rad - seg_end).cwiseAbs().array() <= convergence_rad).all();
    }
    if (send_now) {
      egm::RobotMessage m;
      m.seqno = ++seqno;
      m.tm_ms = static_cast<std::uint32_t>(std::llround(now_s() * 1e3));
      for (int i = 0; i < 6; ++i) m.q_rad[i] = arm.q_rad[i];
      egm::Joints planned{};
      for (int i = 0; i < 6; ++i) planned[i] = q_set[i];
      m.planned_q_rad = planned;
      const Eigen::Vector3d p = arm.X_base_tool0.translation();
      const Eigen::Quaterniond quat(arm.X_base_tool0.rotation());
      m.tcp_position_m = std::array<double, 3>{p.x(), p.y(), p.z()};
      m.tcp_quaternion = std::array<double, 4>{quat.w(), quat.x(), quat.y(), quat.z()};
      m.feedback_time_s =
          std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
              .count();
      m.motor_state = motors_on ? egm::MotorState::on : egm::MotorState::off;
      m.mci_state = egm_active ? egm::MciState::running : egm::MciState::stopped;
      m.rapid_state = rapid_running ? egm::RapidState::running : egm::RapidState::stopped;
      m.convergence_met = converged;
      m.force_active = wrist != nullptr;
      if (wrist) {
        m.force = std::array<double, 6>{wrist_reading.force_N.x(),   wrist_reading.force_N.y(),
                                        wrist_reading.force_N.z(),   wrist_reading.torque_Nm.x(),
                                        wrist_reading.torque_Nm.y(), wrist_reading.torque_Nm.z()};
      }
      m.utilization_percent = 10.0;
      egm::Bytes bytes;
      try {
        bytes = egm::encode(m);
      } catch (const egm::EgmError&) {
        bytes.clear();
      }
      if (garbage) {
        const std::string g = fmt::format("GARBAGE {} \xff\xfe not protobuf", seqno);
        bytes.assign(g.begin(), g.end());
      }
      if (!drop && !silent && !bytes.empty()) {
        if (delay_s > 0.0) {
          delayed.emplace_back(now + std::chrono::duration_cast<SteadyClock::duration>(
                                         std::chrono::duration<double>(delay_s)),
                               std::move(bytes));
        } else if (egm_socket_.send_to(pc_, bytes.data(), bytes.size())) {
          ++egm_sent_;
        }
      }
    }
    if (log_) {
      std::vector<double> row{arm.t_s};
      for (int i = 0; i < 6; ++i) row.push_back(arm.q_rad[i]);
      for (int i = 0; i < 6; ++i) row.push_back(q_set[i]);
      row.insert(row.end(),
                 {plate_true_N, wrist_reading.force_N.z(), motors_on ? 1.0 : 0.0,
                  rapid_running ? 1.0 : 0.0, egm_active ? 1.0 : 0.0, converged ? 1.0 : 0.0});
      log_->row(std::move(row));
    }
    pacer.skip_if_behind();
  }
}

std::string VirtualAbbController::status_line() const {
  std::lock_guard<std::mutex> lock(state_mutex_);
  return fmt::format(
      "motors {} RAPID {} cycles {} EgmRobot sent {} EgmSensor received {} "
      "refused {} logins refused {}",
      rws_state_.ctrl == rws::ControllerState::motoron ? "on" : "off",
      rws::to_string(rws_state_.exec), cycles_.load(), egm_sent_.load(), egm_received_.load(),
      egm_refused_.load(), rws_logic_.refused_logins());
}

}  // namespace testbed::virtual_peer::abb
