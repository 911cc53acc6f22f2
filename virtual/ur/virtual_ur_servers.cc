// The virtual controller's TCP servers: RTDE sessions, the dashboard's text lines, and the
// primary/secondary interfaces (version message first, robot state at 10 Hz, URScript in).
// Each connection has a handler in its port's pool; each request has a deadline from its first
// byte (a dashboard line 2 s, an RTDE package 1 s), and a script over 1 MiB is refused whole.
#include <fmt/format.h>

#include "protocols/dashboard/replies.h"
#include "protocols/primary/robot_state.h"
#include "protocols/primary/version_message.h"
#include "virtual/ur/virtual_ur_controller.h"

namespace testbed::virtual_peer::ur {

namespace primary = protocols::primary;
using net::IoStatus;
using std::chrono::milliseconds;

namespace {

constexpr milliseconds kAcceptPoll{20};
constexpr milliseconds kIo{500};
// A dashboard command must be a whole line within this time of its first byte.
constexpr milliseconds kCommandDeadline{2000};
constexpr std::size_t kMaxCommandBytes = 4096;
// The script ports take a script up to this size; a longer one is refused whole, and the rest of
// its connection discarded until the sender hangs up (never taken for a new script).
constexpr std::size_t kMaxScriptBytes = 1u << 20;
// A script is complete when its sender pauses this long (or hangs up).
constexpr milliseconds kScriptPause{100};

const char* port_name(std::size_t listener) {
  static constexpr const char* kNames[] = {"rtde", "dashboard", "primary", "secondary"};
  return listener < 4 ? kNames[listener] : "?";
}

primary::JointData joint_data(const ControllerSnapshot& s) {
  primary::JointData d;
  for (int i = 0; i < 6; ++i) {
    auto& j = d.joints[i];
    j.q_actual = s.actual_q[i];
    j.q_target = s.target_q[i];
    j.qd_actual = s.actual_qd[i];
    j.voltage_actual = s.robot_mode >= 4 ? 48.0f : 0.0f;
    j.motor_temperature = 30.0f;
    j.micro_temperature = 35.0f;
    j.joint_mode = s.robot_mode == 7 ? 253 : 239;
  }
  return d;
}

}  // namespace

void VirtualUrController::accept_loop() {
  while (running_) {
    bool accepted = false;
    for (std::size_t i = 0; i < listeners_.size() && running_; ++i) {
      if (disconnected_) break;
      // Finished handlers are joined here even when nobody connects: their threads, sockets
      // and sessions go when their connections end.
      pools_[i]->reap();
      auto stream = listeners_[i].accept(milliseconds(accepted ? 0 : kAcceptPoll.count() / 4));
      if (!stream) continue;
      accepted = true;
      bool taken;
      if (i == 0) {
        auto session = std::make_unique<RtdeSession>(next_session_++, std::move(*stream), *this);
        taken = pools_[i]->try_run([session = std::move(session)]() mutable { session->run(); });
      } else if (i == 1) {
        taken = pools_[i]->try_run(
            [this, s = std::move(*stream)]() mutable { serve_dashboard(std::move(s)); });
      } else {
        const bool is_primary = i == 2;
        taken = pools_[i]->try_run([this, s = std::move(*stream), is_primary]() mutable {
          serve_script_port(std::move(s), is_primary);
        });
      }
      if (!taken) {
        // Closed without a byte (the handler and its socket were dropped by try_run): the
        // client sees the connection end and may come back when one of the others has left.
        ++connections_refused_;
        log(
            fmt::format("{} port: a connection refused: {} live connections, the most served at "
                        "once",
                        port_name(i), pools_[i]->max_live()));
      }
    }
    if (disconnected_) std::this_thread::sleep_for(kAcceptPoll);
  }
}

void VirtualUrController::serve_dashboard(net::TcpStream stream) {
  if (stream.write_all(std::string(protocols::dashboard::kWelcomeLine) + "\n", kIo) != IoStatus::ok)
    return;
  // Lines framed here rather than by LineReader: the deadline runs from a command's first byte,
  // so a client that sends a byte now and then cannot keep a command open for ever.
  std::string pending;
  auto first_byte = std::chrono::steady_clock::now();
  while (running_ && !disconnected_) {
    const std::size_t newline = pending.find('\n');
    if (newline == std::string::npos) {
      if (pending.size() > kMaxCommandBytes) {
        log(fmt::format("dashboard: a command over {} bytes without a newline; closing",
                        kMaxCommandBytes));
        break;
      }
      if (!pending.empty() && std::chrono::steady_clock::now() - first_byte > kCommandDeadline) {
        log(fmt::format("dashboard: a command not complete within {} ms of its first byte; closing",
                        kCommandDeadline.count()));
        break;
      }
      char chunk[1024];
      std::size_t got = 0;
      const IoStatus s = stream.read_some(chunk, sizeof chunk, got, milliseconds(100));
      if (s == IoStatus::timeout) continue;
      if (s != IoStatus::ok) break;
      if (pending.empty()) first_byte = std::chrono::steady_clock::now();
      pending.append(chunk, got);
      continue;
    }
    std::string line = pending.substr(0, newline);
    pending.erase(0, newline + 1);
    // The next command's bytes (if any) came with this one: its deadline starts now.
    first_byte = std::chrono::steady_clock::now();
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::string reply;
    bool quit = false;
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      // The state behind the replies is shared by every connection; "quit" ends this one.
      reply = dashboard_->handle(line, now_s());
      quit = line == "quit";
      if (!quit && (line == "stop" || line == "power off" || line == "shutdown")) {
        stop_program(line.c_str());
      }
      note(fmt::format("{:.3f} dashboard: '{}' -> '{}'", now_s(), line, reply));
    }
    if (stream.write_all(reply + "\n", kIo) != IoStatus::ok || quit) break;
  }
}

void VirtualUrController::serve_script_port(net::TcpStream stream, bool is_primary) {
  const protocols::rtde::ControllerVersion v = controller_version();
  primary::VersionMessage version;
  version.timestamp = static_cast<std::uint64_t>(now_s() * 1e6);
  version.major = static_cast<std::uint8_t>(v.major);
  version.minor = static_cast<std::uint8_t>(v.minor);
  version.bugfix = static_cast<std::int32_t>(v.bugfix);
  version.build = static_cast<std::int32_t>(v.build);
  const auto hello = primary::encode_version_message(version);
  if (stream.write_all(hello.data(), hello.size(), kIo) != IoStatus::ok) return;
  std::string script;
  bool discarding = false;  // the rest of a script that was over kMaxScriptBytes
  long discarded_bytes = 0;
  auto last_byte = std::chrono::steady_clock::now();
  auto next_state = std::chrono::steady_clock::now();
  std::uint64_t seen = 0;
  bool writing = true;
  const char* port = is_primary ? "primary" : "secondary";
  while (running_ && !disconnected_) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= next_state) {
      next_state = now + milliseconds(100);  // 10 Hz, as the robot sends state here
      ControllerSnapshot s;
      if (wait_cycle(seen, s, milliseconds(0)) || seen > 0) {
        std::lock_guard<std::mutex> lock(snapshot_mutex_);
        s = snapshot_;
      }
      primary::RobotState state;
      primary::RobotModeData mode;
      mode.timestamp = static_cast<std::uint64_t>(s.timestamp_s * 1e6);
      mode.is_robot_power_on = s.robot_mode >= 4;
      mode.is_emergency_stopped = s.safety_mode == 6 || s.safety_mode == 7;
      mode.is_protective_stopped = s.safety_mode == 3;
      mode.is_program_running = s.runtime_state == 2;
      mode.robot_mode = static_cast<std::uint8_t>(s.robot_mode);
      mode.control_mode = s.teach_mode ? 1 : 0;
      mode.target_speed_fraction = s.target_speed_fraction;
      mode.speed_scaling = s.speed_scaling;
      state.robot_mode = mode;
      state.joint_data = joint_data(s);
      state.cartesian_info = primary::CartesianInfo{s.actual_tcp_pose, {}};
      const auto bytes = primary::encode_robot_state(state);
      // A sender that hung up after its script still has the script in our buffer: keep
      // reading until the end of the stream, and only then stop.
      if (!writing || stream.write_all(bytes.data(), bytes.size(), kIo) != IoStatus::ok) {
        writing = false;
      }
    }
    char chunk[4096];
    std::size_t got = 0;
    const IoStatus r = stream.read_some(chunk, sizeof chunk, got, milliseconds(20));
    if (r == IoStatus::ok) {
      last_byte = std::chrono::steady_clock::now();
      if (discarding) {
        discarded_bytes += static_cast<long>(got);
        continue;
      }
      if (script.size() + got > kMaxScriptBytes) {
        // Refused whole, and everything after it on this connection: a pause in the sender
        // (a stall of its machine) must not make the tail a script of its own, which would
        // run what nobody wrote. The sender connects again for its next script.
        discarding = true;
        discarded_bytes = static_cast<long>(script.size() + got);
        script.clear();
        script.shrink_to_fit();
        ++scripts_refused_;
        log(
            fmt::format("{} port: a script over {} bytes refused, not run; the rest of this "
                        "connection is discarded",
                        port, kMaxScriptBytes));
        continue;
      }
      script.append(chunk, got);
      continue;
    }
    // A script is complete when the sender pauses or hangs up.
    const bool idle = std::chrono::steady_clock::now() - last_byte > kScriptPause;
    if (discarding && r != IoStatus::timeout) {
      log(fmt::format("{} port: the refused script's connection closed ({} bytes discarded)", port,
                      discarded_bytes));
    }
    if (!script.empty() && (idle || r != IoStatus::timeout)) {
      log(fmt::format("{} port: {} bytes of URScript", port, script.size()));
      run_script(script);
      script.clear();
    }
    if (r != IoStatus::timeout) break;
  }
}

}  // namespace testbed::virtual_peer::ur
