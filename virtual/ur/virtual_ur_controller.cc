#include "virtual/ur/virtual_ur_controller.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "outputs/async_csv_writer.h"
#include "outputs/paper_image.h"
#include "tool/ink_recorder.h"
#include "virtual/cycle_pacer.h"
#include "virtual/ur/output_fields.h"
#include "virtual/ur/printable_text.h"

namespace testbed::virtual_peer::ur {

namespace rtde = protocols::rtde;
namespace urs = protocols::urscript;
using dashboard::RobotMode;
using dashboard::SafetyStatus;

namespace {

// A booted robot's controller clock: URCL takes a timestamp under 40 s for a controller still
// booting, so the virtual one starts where a robot stands a minute after power-up.
constexpr double kControllerClockStart_s = 60.0;
// controller_log.txt's bound: a controller serving clients for days must not grow its log in
// memory without end (dashboard commands are logged, and any client may send them); the last
// kMaxMessages are kept.
constexpr std::size_t kMaxMessages = 20000;

Vector6 to6(const Eigen::VectorXd& v) {
  Vector6 a{};
  for (int i = 0; i < 6 && i < v.size(); ++i) a[i] = v[i];
  return a;
}

// UR's pose vector: position (m) and rotation vector (rad), base frame.
Vector6 pose_vector(const Eigen::Isometry3d& X) {
  const Eigen::AngleAxisd aa(X.rotation());
  const Eigen::Vector3d r = aa.axis() * aa.angle();
  return {X.translation().x(), X.translation().y(), X.translation().z(), r.x(), r.y(), r.z()};
}

std::uint32_t safety_bits(SafetyStatus s) {
  // RTDE safety_status_bits: 0 normal, 1 reduced, 2 protective stop, 3 recovery, 4 safeguard
  // stop, 5 system e-stop, 6 robot e-stop, 7 emergency stopped, 8 violation, 9 fault,
  // 10 stopped due to safety.
  switch (s) {
    case SafetyStatus::NORMAL:
      return 1u << 0;
    case SafetyStatus::REDUCED:
      return 1u << 1;
    case SafetyStatus::PROTECTIVE_STOP:
      return (1u << 2) | (1u << 10);
    case SafetyStatus::ROBOT_EMERGENCY_STOP:
      return (1u << 6) | (1u << 7) | (1u << 10);
    case SafetyStatus::SYSTEM_EMERGENCY_STOP:
      return (1u << 5) | (1u << 7) | (1u << 10);
    default:
      return 1u << 10;
  }
}

}  // namespace

VirtualUrController::VirtualUrController(VirtualUrOptions options, VirtualUrCell cell)
    : options_(std::move(options)),
      cell_(std::move(cell)),
      cycle_s_(options_.e_series ? 0.002 : 0.008) {
  status_.e_series = options_.e_series;
  if (!options_.e_series) status_.polyscope_version = "3.15.7.106331";
  if (!options_.start_powered_off) status_.robot_mode = RobotMode::RUNNING;
  dashboard_ = std::make_unique<DashboardLogic>(status_, options_.programs_dir);
  for (const FaultEvent& f : options_.faults) timed_faults_.push_back(f);
  hal::sim::SimCellSpec spec = cell_.sim_spec;
  spec.control_period_s = cycle_s_;
  sim_ = std::make_unique<hal::sim::SimBackend>(spec);
  if (!options_.out_dir.empty()) {
    std::filesystem::create_directories(options_.out_dir);
    ink_ = std::make_unique<tool::InkRecorder>(
        cell_.paper, cell_.drawing ? options_.out_dir / "ink.csv" : std::filesystem::path());
    log_ = std::make_unique<outputs::AsyncCsvWriter>(
        options_.out_dir / "log.csv",
        std::vector<std::string>{"t", "q0", "q1", "q2", "q3", "q4", "q5", "q_set0", "q_set1",
                                 "q_set2", "q_set3", "q_set4", "q_set5", "tool_force_N",
                                 "robot_mode", "safety_status", "program_running"},
        1 << 16, outputs::QueueFullPolicy::drop);
  }
  std::sort(timed_faults_.begin(), timed_faults_.end(),
            [](const FaultEvent& a, const FaultEvent& b) { return a.at_s < b.at_s; });
}

VirtualUrController::~VirtualUrController() { stop(); }

rtde::ControllerVersion VirtualUrController::controller_version() const {
  return options_.e_series ? rtde::ControllerVersion{5, 11, 1, 108318}
                           : rtde::ControllerVersion{3, 15, 7, 106331};
}

double VirtualUrController::now_s() const {
  return kControllerClockStart_s + (sim_ ? sim_->world().time_s() : 0.0);
}

void VirtualUrController::add_observer(std::function<void(const testbed::sim::World&)> o) {
  sim_->add_observer(std::move(o));
}

void VirtualUrController::start() {
  if (running_) return;
  rig_ = sim_->make_rig();
  if (hal::Result r = rig_->start(); !r) {
    throw std::runtime_error("virtual UR: the simulated arm did not start: " + r.message);
  }
  hal::ArmState state;
  rig_->arm().read(state);
  q_set_ = state.q_rad;
  qd_set_ = Eigen::VectorXd::Zero(q_set_.size());

  const auto listen = [this](std::uint16_t port) {
    listeners_.push_back(net::TcpListener::bind(options_.host, port));
    return listeners_.back().port();
  };
  ports_.rtde = listen(options_.rtde_port);
  ports_.dashboard = listen(options_.dashboard_port);
  ports_.primary = listen(options_.primary_port);
  ports_.secondary = listen(options_.secondary_port);

  for (std::size_t i = 0; i < listeners_.size(); ++i) {
    pools_.push_back(std::make_unique<ConnectionPool>(
        std::max<std::size_t>(1, options_.max_connections_per_port),
        [this](const std::string& what) { log("connection handler: " + what); }));
  }
  running_ = true;
  physics_ = std::thread([this] { physics_loop(); });
  acceptor_ = std::thread([this] { accept_loop(); });
}

void VirtualUrController::stop() {
  if (stopped_ || !running_) return;
  stopped_ = true;
  running_ = false;
  snapshot_cv_.notify_all();
  if (physics_.joinable()) physics_.join();
  if (acceptor_.joinable()) acceptor_.join();
  // Every handler polls serving() (false now) within its poll period: they all end.
  for (auto& pool : pools_) pool->join_all();
  for (auto& l : listeners_) l.close();
  if (rig_) rig_->stop();
  write_outputs();
}

void VirtualUrController::write_outputs() {
  log_.reset();  // flushes
  if (!ink_) return;
  ink_->flush();
  if (cell_.drawing) {
    outputs::write_png(options_.out_dir / "paper.png",
                       outputs::draw_paper(ink_->paper_geometry(), ink_->strokes_on_paper(),
                                           {4.0, tool::kPenWidth_m * 1e3, 50.0, "virtual UR"}));
  }
  std::ofstream messages(options_.out_dir / "controller_log.txt");
  std::lock_guard<std::mutex> lock(state_mutex_);
  if (messages_dropped_ > 0) {
    messages << fmt::format("({} earlier messages not kept: the log keeps the last {})\n",
                            messages_dropped_, kMaxMessages);
  }
  for (const std::string& m : messages_) messages << m << "\n";
}

int VirtualUrController::ink_strokes() const { return ink_ ? ink_->stroke_count() : 0; }

void VirtualUrController::log(const std::string& line) {
  std::lock_guard<std::mutex> lock(state_mutex_);
  note(fmt::format("{:.3f} {}", now_s(), line));
}

void VirtualUrController::note(const std::string& line) {
  messages_.push_back(printable(line));
  if (messages_.size() > kMaxMessages) {
    messages_.pop_front();  // the latest are what explain how a run ended
    ++messages_dropped_;
  }
}

std::size_t VirtualUrController::live_connections() {
  std::size_t n = 0;
  for (auto& pool : pools_) n += pool->live();
  return n;
}

void VirtualUrController::inject(const FaultEvent& fault) {
  std::lock_guard<std::mutex> lock(state_mutex_);
  immediate_faults_.push_back(fault);
}

void VirtualUrController::stop_program(const char* why) {
  if (program_) note(fmt::format("{:.3f} program stopped: {}", now_s(), why));
  program_.reset();
  status_.program_state = dashboard::ProgramState::STOPPED;
}

void VirtualUrController::apply_fault(const FaultEvent& f) {
  note(fmt::format("{:.3f} fault injected: {} {}", now_s(), to_string(f.kind), f.argument));
  switch (f.kind) {
    case FaultKind::drop:
    case FaultKind::delay:
      packet_faults_.apply(f);
      break;
    case FaultKind::disconnect:
      disconnected_ = true;
      break;
    case FaultKind::protective_stop:
      dashboard_->protective_stop(now_s());
      stop_program("protective stop");
      break;
    case FaultKind::estop:
      dashboard_->emergency_stop();
      stop_program("emergency stop");
      break;
    case FaultKind::power_off:
      dashboard_->power_off();
      stop_program("power off");
      break;
  }
}

void VirtualUrController::poll_control_file() {
  if (options_.control_file.empty()) return;
  std::ifstream in(options_.control_file);
  if (!in) return;
  in.seekg(static_cast<std::streamoff>(control_file_offset_));
  std::string line;
  while (std::getline(in, line)) {
    control_file_offset_ += line.size() + 1;
    if (line.empty() || line[0] == '#') continue;
    try {
      inject(parse_fault(line, false));
    } catch (const std::invalid_argument& e) {
      log(fmt::format("control file: {}", e.what()));
    }
  }
}

void VirtualUrController::physics_loop() {
  request_realtime_priority(60);
  CyclePacer pacer(cycle_s_);
  const long control_file_every = std::max(1L, std::lround(0.1 / cycle_s_));
  hal::ArmState arm;
  rig_->arm().read(arm);
  for (long k = 1; running_; ++k) {
    pacer.wait();
    if (k % control_file_every == 0) poll_control_file();

    hal::ArmCommand command;
    bool program_running = false;
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      const double t = now_s();
      dashboard_->advance(t);
      for (const FaultEvent& f : immediate_faults_) apply_fault(f);
      immediate_faults_.clear();
      while (program_started_s_ >= 0.0 && !timed_faults_.empty() &&
             t - program_started_s_ >= timed_faults_.front().at_s) {
        apply_fault(timed_faults_.front());
        timed_faults_.erase(timed_faults_.begin());
      }
      const bool can_move =
          status_.robot_mode == RobotMode::RUNNING && status_.safety_status == SafetyStatus::NORMAL;
      if (pending_program_) {
        if (can_move) {
          program_.emplace(*pending_program_, q_set_, cycle_s_);
          status_.program_state = dashboard::ProgramState::PLAYING;
          program_started_s_ = t;
          note(fmt::format("{:.3f} control program started", t));
        } else {
          note(fmt::format("{:.3f} control program refused: robot mode {}, safety {}", t,
                           dashboard::to_string(status_.robot_mode),
                           dashboard::to_string(status_.safety_status)));
        }
        pending_program_.reset();
      }
      if (!can_move && program_) stop_program("the robot cannot move");
      const double scaling = (speed_slider_mask_ & 1u) ? std::clamp(speed_slider_, 0.0, 1.0)
                                                       : status_.speed_slider_fraction;
      if (program_) {
        ProgramRegisters regs;
        regs.command = inputs_.input_int[urs::kCommandRegister];
        regs.watchdog_counter = inputs_.input_int[urs::kWatchdogRegister];
        for (int i = 0; i < 9; ++i)
          regs.args[i] = inputs_.input_double[urs::kFirstArgumentRegister + i];
        const InterpreterOutput out = program_->step(regs, scaling, arm.q_rad);
        inputs_.output_int[urs::kStatusRegister] = static_cast<int>(out.status);
        inputs_.output_int[urs::kWatchdogEchoRegister] = regs.watchdog_counter;
        inputs_.teach_mode = out.teach_mode;
        q_set_ = out.q_set_rad;
        qd_set_ = out.qd_set_rad_s;
        if (out.error) {
          note(fmt::format("{:.3f} {}", t, *out.error));
          dashboard_->protective_stop(t);
          stop_program("bad command");
        } else if (program_->finished() && out.qd_set_rad_s.isZero()) {
          note(fmt::format("{:.3f} watchdog: the PC went quiet, arm stopped", t));
          program_.reset();
          status_.program_state = dashboard::ProgramState::STOPPED;
        }
        program_running = static_cast<bool>(program_);
      } else {
        // Brakes on, or no program: the set point stays where the arm is.
        qd_set_.setZero();
        if (!can_move) q_set_ = arm.q_rad;
      }
      inputs_.target_speed_fraction = scaling;
      command.q_rad = q_set_;
      command.qd_rad_s = qd_set_;
    }
    if (hal::Result r = rig_->arm().write(command); !r) {
      std::lock_guard<std::mutex> lock(state_mutex_);
      note(fmt::format("{:.3f} arm refused the set point: {}", now_s(), r.message));
      dashboard_->protective_stop(now_s());
      stop_program("arm fault");
      rig_->arm().deactivate();
      rig_->arm().activate();
    }
    if (hal::Result r = rig_->clock().wait_for_tick(); !r) {
      log("physics: " + r.message);
      break;
    }
    rig_->arm().read(arm);
    hal::ForceReading force;
    if (rig_->has_tool_force()) rig_->tool_force().read(force);
    const double tool_force_N = force.force_N.z();

    ControllerSnapshot s;
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      s = inputs_;
      s.robot_mode = static_cast<std::int32_t>(status_.robot_mode);
      s.safety_mode = static_cast<std::int32_t>(status_.safety_status);
      s.runtime_state = program_running ? 2u : 1u;
      // robot_status_bits: 0 power on, 1 program running, 2 teach button, 3 power button.
      s.robot_status_bits =
          (status_.robot_mode >= RobotMode::POWER_ON ? 1u : 0u) | (program_running ? 2u : 0u);
      s.safety_status_bits = safety_bits(status_.safety_status);
      s.speed_scaling =
          status_.safety_status == SafetyStatus::NORMAL ? s.target_speed_fraction : 0.0;
    }
    s.cycle = static_cast<std::uint64_t>(k);
    s.timestamp_s = now_s();
    s.actual_q = to6(arm.q_rad);
    s.actual_qd = to6(arm.qd_rad_s);
    s.target_q = to6(command.q_rad);
    s.target_qd = to6(command.qd_rad_s);
    s.actual_tcp_pose = pose_vector(arm.X_base_tool0);
    s.target_tcp_pose = s.actual_tcp_pose;
    // The paper pushes the pen back along -z of the flange: the external force on the TCP.
    const Eigen::Vector3d f_base =
        arm.X_base_tool0.rotation() * Eigen::Vector3d(0.0, 0.0, -tool_force_N);
    s.actual_tcp_force = {f_base.x(), f_base.y(), f_base.z(), 0.0, 0.0, 0.0};
    {
      std::lock_guard<std::mutex> lock(snapshot_mutex_);
      snapshot_ = s;
    }
    snapshot_cv_.notify_all();
    cycles_ = k;
    record(arm, tool_force_N);
    pacer.skip_if_behind();
  }
  snapshot_cv_.notify_all();
}

void VirtualUrController::record(const hal::ArmState& arm, double tool_force_N) {
  if (!log_) return;
  const double t = arm.t_s;
  if (cell_.drawing && ink_) {
    ink_->add(t, cell_.tool.tip_position_base(arm.X_base_tool0, tool_force_N), tool_force_N);
  }
  std::vector<double> row{t};
  for (int i = 0; i < 6; ++i) row.push_back(arm.q_rad[i]);
  for (int i = 0; i < 6; ++i) row.push_back(q_set_[i]);
  std::lock_guard<std::mutex> lock(state_mutex_);
  row.push_back(tool_force_N);
  row.push_back(static_cast<double>(status_.robot_mode));
  row.push_back(static_cast<double>(status_.safety_status));
  row.push_back(program_ ? 1.0 : 0.0);
  log_->row(std::move(row));
}

bool VirtualUrController::wait_cycle(std::uint64_t& seen, ControllerSnapshot& out,
                                     std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(snapshot_mutex_);
  const bool got = snapshot_cv_.wait_for(
      lock, timeout, [&] { return snapshot_.cycle > seen || !running_.load(); });
  if (!got || snapshot_.cycle <= seen) return false;
  out = snapshot_;
  seen = snapshot_.cycle;
  return true;
}

std::vector<std::string> VirtualUrController::claim_inputs(int session,
                                                           const std::vector<std::string>& names) {
  std::lock_guard<std::mutex> lock(state_mutex_);
  std::vector<std::string> result(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (const auto& [field, owner] : input_owners_) {
      if (field == names[i] && owner != session) result[i] = "IN_USE";
    }
  }
  if (std::all_of(result.begin(), result.end(), [](const std::string& r) { return r.empty(); })) {
    for (const std::string& n : names) input_owners_.emplace_back(n, session);
  }
  return result;
}

void VirtualUrController::release_inputs(int session) {
  std::lock_guard<std::mutex> lock(state_mutex_);
  std::erase_if(input_owners_, [session](const auto& e) { return e.second == session; });
}

void VirtualUrController::write_inputs(const std::vector<std::string>& names,
                                       const std::vector<rtde::Value>& values) {
  std::lock_guard<std::mutex> lock(state_mutex_);
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) {
    const std::string& n = names[i];
    const rtde::Value& v = values[i];
    if (const int i = register_index(n, "input_int_register_"); i >= 0 && i < 48) {
      inputs_.input_int[i] = std::get<std::int32_t>(v);
    } else if (const int i = register_index(n, "input_double_register_"); i >= 0 && i < 48) {
      inputs_.input_double[i] = std::get<double>(v);
    } else if (n == "speed_slider_mask") {
      speed_slider_mask_ = std::get<std::uint32_t>(v);
    } else if (n == "speed_slider_fraction") {
      speed_slider_ = std::get<double>(v);
      if (speed_slider_mask_ & 1u)
        status_.speed_slider_fraction = std::clamp(speed_slider_, 0.0, 1.0);
    } else if (n == "standard_digital_output") {
      inputs_.standard_digital_output = std::get<std::uint8_t>(v);
    } else if (n == "input_bit_registers0_to_31") {
      inputs_.input_bits = (inputs_.input_bits & ~0xFFFFFFFFull) | std::get<std::uint32_t>(v);
    }
  }
}

bool VirtualUrController::take_dropped_packet() {
  std::lock_guard<std::mutex> lock(state_mutex_);
  if (!packet_faults_.take_drop()) return false;
  ++dropped_total_;
  return true;
}

double VirtualUrController::take_packet_delay_s() {
  std::lock_guard<std::mutex> lock(state_mutex_);
  return packet_faults_.take_delay_s();
}

void VirtualUrController::run_script(const std::string& script) {
  std::lock_guard<std::mutex> lock(state_mutex_);
  if (const auto program = urs::parse_control_program(script)) {
    pending_program_ = *program;
    ++scripts_run_;
    note(fmt::format("{:.3f} script: the testbed control program (watchdog {} s)", now_s(),
                     program->watchdog_s));
  } else {
    ++scripts_ignored_;
    const std::string first = script.substr(0, script.find('\n'));
    note(fmt::format("{:.3f} script acknowledged, not run ({} bytes): {}", now_s(), script.size(),
                     first.substr(0, 80)));
  }
}

std::string VirtualUrController::status_line() const {
  std::lock_guard<std::mutex> lock(state_mutex_);
  return fmt::format("robot {} safety {} program {} cycles {} dropped {}",
                     dashboard::to_string(status_.robot_mode),
                     dashboard::to_string(status_.safety_status), program_ ? "running" : "stopped",
                     cycles_.load(), dropped_total_.load());
}

}  // namespace testbed::virtual_peer::ur
