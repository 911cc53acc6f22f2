#pragma once
// The virtual UR controller: the MuJoCo UR5 cell run in real time behind the robot's network
// interfaces, so the `ur` backend (and other UR software) can drive the simulation as a robot.
//
//   RTDE 30004        protocols/rtde, virtual/ur/rtde_server
//   dashboard 29999   protocols/dashboard, virtual/ur/dashboard_logic
//   primary 30001, secondary 30002   version message, robot state at 10 Hz, URScript in
//
// Each port's connections are served by its own bounded pool of handler threads
// (virtual/ur/connection_pool): a client's session ends when its socket closes or a request
// misses its deadline, and is reaped then, its RTDE inputs released for the next client. A
// connection beyond the bound of live ones is closed at once; the bound is on live connections,
// never on how many the controller has served.
//
// One physics thread owns the cell: each controller cycle (2 ms e-Series, 8 ms CB3) it runs
// the control program's register protocol (virtual/ur/motion_interpreter), steps the physics
// through the cycle, and publishes the state the interfaces report. It measures what the
// physics did (ink.csv from the pen's contact, log.csv) in its own run folder.
#include <Eigen/Geometry>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "hal/sim/sim_backend.h"
#include "net/tcp.h"
#include "protocols/urscript/control_program.h"
#include "scenario/scenario.h"
#include "tool/tool_model.h"
#include "virtual/packet_faults.h"
#include "virtual/ur/connection_pool.h"
#include "virtual/ur/controller_snapshot.h"
#include "virtual/ur/dashboard_logic.h"
#include "virtual/ur/fault_plan.h"
#include "virtual/ur/motion_interpreter.h"
#include "virtual/ur/rtde_server.h"

namespace testbed::tool {
class InkRecorder;
}
namespace testbed::outputs {
class AsyncCsvWriter;
}

namespace testbed::virtual_peer::ur {

struct VirtualUrOptions {
  std::string host = "127.0.0.1";
  // 0 picks a free port (tests); ports() tells which.
  std::uint16_t rtde_port = 30004, dashboard_port = 29999;
  std::uint16_t primary_port = 30001, secondary_port = 30002;
  bool e_series = true;                       // 500 Hz, URControl 5.11; else CB3: 125 Hz, 3.15
  bool start_powered_off = false;             // else booted, powered, brakes released (RUNNING)
  std::filesystem::path programs_dir;         // the robot's /programs (dashboard `load`)
  std::filesystem::path out_dir;              // log.csv, ink.csv, paper.png (empty: none)
  std::vector<FaultEvent> faults;             // timed, from the control program's start
  std::filesystem::path control_file;         // faults appended as lines while running
  std::size_t max_connections_per_port = 32;  // live at once; more are closed at accept
};

// The cell, from the scenario (the app builds it).
struct VirtualUrCell {
  hal::sim::SimCellSpec sim_spec;
  tool::ToolModel tool;
  scenario::PaperConfig paper;
  bool drawing = true;
};

struct VirtualUrPorts {
  std::uint16_t rtde = 0, dashboard = 0, primary = 0, secondary = 0;
};

class VirtualUrController : public RtdeHost {
 public:
  VirtualUrController(VirtualUrOptions options, VirtualUrCell cell);
  ~VirtualUrController() override;

  // Loads the cell (throws sim::SimError). start() binds the ports and starts the threads
  // (throws net::NetError).
  void start();
  // Stops serving, writes the run folder's files; idempotent.
  void stop();
  VirtualUrPorts ports() const { return ports_; }
  double cycle_s() const { return cycle_s_; }
  // Faults by hand (tests, control file): applied at the next cycle.
  void inject(const FaultEvent& fault);
  // The cell's world and ink, for a renderer (before start()).
  const testbed::sim::World& world() const { return sim_->world(); }
  const tool::InkRecorder* ink() const { return ink_.get(); }
  // Called on the physics thread after every cycle (renderer); before start().
  void add_observer(std::function<void(const testbed::sim::World&)> observer);
  // Counters for the summary line and tests.
  long cycles() const { return cycles_.load(); }
  long packets_dropped() const { return dropped_total_.load(); }
  long scripts_run() const { return scripts_run_.load(); }
  long scripts_ignored() const { return scripts_ignored_.load(); }
  long scripts_refused() const { return scripts_refused_.load(); }          // over 1 MiB, not run
  long connections_refused() const { return connections_refused_.load(); }  // over the bound
  std::size_t live_connections();  // all ports, after reaping the finished ones
  int ink_strokes() const;
  std::string status_line() const;

  // RtdeHost
  protocols::rtde::ControllerVersion controller_version() const override;
  double controller_rate_hz() const override { return 1.0 / cycle_s_; }
  bool wait_cycle(std::uint64_t& seen, ControllerSnapshot& out,
                  std::chrono::milliseconds timeout) override;
  std::vector<std::string> claim_inputs(int session,
                                        const std::vector<std::string>& names) override;
  void release_inputs(int session) override;
  void write_inputs(const std::vector<std::string>& names,
                    const std::vector<protocols::rtde::Value>& values) override;
  bool take_dropped_packet() override;
  double take_packet_delay_s() override;
  bool serving() const override { return running_.load() && !disconnected_.load(); }
  void log(const std::string& line) override;

 private:
  void physics_loop();
  void accept_loop();
  void serve_dashboard(net::TcpStream stream);
  void serve_script_port(net::TcpStream stream, bool primary);
  void run_script(const std::string& script);
  void apply_fault(const FaultEvent& f);  // state_mutex_ held
  void poll_control_file();
  void stop_program(const char* why);  // state_mutex_ held
  void record(const hal::ArmState& arm, double tool_force_N);
  void write_outputs();
  double now_s() const;  // controller time
  // One line for controller_log.txt: timestamped by the caller, made printable; the oldest go
  // (counted) beyond a bound. state_mutex_ held.
  void note(const std::string& line);

  VirtualUrOptions options_;
  VirtualUrCell cell_;
  double cycle_s_;
  VirtualUrPorts ports_;
  std::unique_ptr<hal::sim::SimBackend> sim_;
  std::unique_ptr<hal::Rig> rig_;
  std::vector<net::TcpListener> listeners_;

  // Controller state, under state_mutex_.
  mutable std::mutex state_mutex_;
  UrControllerStatus status_;
  std::unique_ptr<DashboardLogic> dashboard_;
  ControllerSnapshot inputs_;  // the input registers and slider as clients wrote them
  double speed_slider_ = 1.0;
  std::uint32_t speed_slider_mask_ = 0;
  std::vector<std::pair<std::string, int>> input_owners_;  // field -> session
  std::optional<MotionInterpreter> program_;
  std::optional<protocols::urscript::ControlProgramOptions> pending_program_;
  double program_started_s_ = -1.0;
  std::vector<FaultEvent> timed_faults_;
  std::vector<FaultEvent> immediate_faults_;
  PacketFaults packet_faults_;
  Eigen::VectorXd q_set_, qd_set_;
  std::deque<std::string> messages_;
  long messages_dropped_ = 0;

  // The latest cycle, for the interfaces.
  mutable std::mutex snapshot_mutex_;
  std::condition_variable snapshot_cv_;
  ControllerSnapshot snapshot_;

  std::unique_ptr<tool::InkRecorder> ink_;
  std::unique_ptr<outputs::AsyncCsvWriter> log_;

  std::atomic<bool> running_{false};
  std::atomic<bool> disconnected_{false};
  std::atomic<long> cycles_{0}, dropped_total_{0}, scripts_run_{0}, scripts_ignored_{0};
  std::atomic<long> scripts_refused_{0}, connections_refused_{0};
  std::thread physics_, acceptor_;
  std::vector<std::unique_ptr<ConnectionPool>> pools_;  // by listener: rtde, dashboard, primary,
                                                        // secondary
  std::atomic<int> next_session_{1};
  std::size_t control_file_offset_ = 0;
  bool stopped_ = false;
};

}  // namespace testbed::virtual_peer::ur
