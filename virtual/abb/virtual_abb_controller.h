#pragma once
// The virtual IRC5: the MuJoCo IRB120 cell run in real time behind the robot's network
// interfaces, so the `abb` backend (and other EGM/RWS software) can drive the simulation as a
// robot running the project's RAPID module (hal/abb/rapid/TestbedEGM.mod).
//
//   RWS 1.0 (HTTP, digest auth)   protocols/rws, virtual/abb/rws_logic
//   EGM (UDP, joint mode)         protocols/egm: EgmRobot to the PC's address and port
//                                 every sample period, EgmSensor targets back
//
// One physics thread owns the cell and runs the controller's 4 ms motion cycle: the state RWS
// set (motors, RAPID), the faults due, and while RAPID runs the module's EGM session: every
// sample period (egm_sample_ms, a multiple of 4 ms) it starts a new segment towards the newest
// EgmSensor target (interpolated over the period with the speed reference as feed-forward, the
// step limited by the joints' speeds as \MaxSpeedDeviation does), steps the physics, and sends
// EgmRobot with the measured joints, the flange pose, the motor/RAPID/EGM states, convergence
// (every joint within egm_convergence_deg of its target) and the wrist sensor's force as
// measuredForce (fcActive). No EgmSensor for egm_comm_timeout_s and RAPID stops as a real one
// does (event 41822). Its run folder: log.csv (joints, targets, the plate's true force, the
// wrist force reported), controller_log.txt (the event log).
#include <Eigen/Core>
#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "hal/sim/sim_backend.h"
#include "net/udp.h"
#include "protocols/egm/egm_codec.h"
#include "virtual/abb/fault_plan.h"
#include "virtual/abb/rws_logic.h"
#include "virtual/packet_faults.h"

namespace httplib {
class Server;
}
namespace testbed::outputs {
class AsyncCsvWriter;
}

namespace testbed::virtual_peer::abb {

struct VirtualAbbOptions {
  std::string host = "127.0.0.1";     // RWS is served here; EGM is sent from here
  std::uint16_t rws_port = 80;        // 0: a free one (ports() tells)
  std::uint16_t egm_port = 0;         // the controller's own UDP port (0: a free one)
  std::string pc_host = "127.0.0.1";  // the UdpUc device: remote address ...
  std::uint16_t pc_port = 6510;       // ... and remote port (the PC's EGM server)
  int sample_rate_ms = 4;             // egm_sample_ms before RWS sets it
  double comm_timeout_s = 1.0;        // egm_comm_timeout_s before RWS sets it
  double convergence_deg = 0.5;       // egm_convergence_deg
  std::string user = "Default User";
  std::string password = "robotics";
  std::filesystem::path out_dir;   // log.csv, controller_log.txt (empty: none)
  std::vector<FaultEvent> faults;  // timed, from RAPID's start
};

struct VirtualAbbPorts {
  std::uint16_t rws = 0, egm = 0;
};

class VirtualAbbController {
 public:
  // Loads the cell (throws sim::SimError); its control period is the 4 ms motion cycle.
  VirtualAbbController(VirtualAbbOptions options, hal::sim::SimCellSpec cell);
  ~VirtualAbbController();

  // Binds RWS and the EGM socket and starts the threads (throws net::NetError).
  void start();
  // Stops serving, writes the run folder; idempotent.
  void stop();
  VirtualAbbPorts ports() const { return ports_; }
  static constexpr double kMotionCycle_s = 0.004;

  // Counters for the summary line and tests.
  long cycles() const { return cycles_.load(); }
  long egm_sent() const { return egm_sent_.load(); }
  long egm_received() const { return egm_received_.load(); }
  long egm_refused() const { return egm_refused_.load(); }
  long refused_logins() const;
  std::string status_line() const;
  // The controller's event log so far.
  std::vector<std::string> messages() const;

 private:
  void physics_loop();
  void egm_receive_loop();
  void on_rws_event(RwsEvent e);            // state_mutex_ held
  void start_egm(double t);                 // state_mutex_ held
  void stop_rapid(const std::string& why);  // state_mutex_ held
  void apply_fault(const FaultEvent& f);    // state_mutex_ held
  void message(const std::string& line);    // state_mutex_ held
  double now_s() const;
  void write_outputs();

  VirtualAbbOptions options_;
  VirtualAbbPorts ports_;
  std::unique_ptr<hal::sim::SimBackend> sim_;
  std::unique_ptr<hal::Rig> rig_;
  std::unique_ptr<httplib::Server> http_;
  net::UdpSocket egm_socket_;
  net::UdpEndpoint pc_;

  // Controller state, under state_mutex_.
  mutable std::mutex state_mutex_;
  RwsControllerState rws_state_;
  RwsLogic rws_logic_;
  bool egm_active_ = false;   // the RAPID module's EGM session (from RAPID start)
  bool egm_restart_ = false;  // a new session: the physics thread restarts its segments
  bool egm_channel_ = false;  // EgmRobot streaming (from the first start: state keeps coming)
  double rapid_started_s_ = -1.0;
  int sample_cycles_ = 1;  // motion cycles per EGM sample
  double comm_timeout_s_ = 1.0;
  double convergence_rad_ = 0.0;
  std::vector<FaultEvent> timed_faults_;
  PacketFaults packet_faults_;
  bool silent_ = false, garbage_ = false;
  std::vector<std::string> messages_;

  // The newest EgmSensor, under target_mutex_.
  mutable std::mutex target_mutex_;
  std::optional<protocols::egm::SensorMessage> target_;
  std::uint64_t target_count_ = 0;
  std::chrono::steady_clock::time_point target_at_{};

  std::unique_ptr<outputs::AsyncCsvWriter> log_;
  std::atomic<bool> running_{false};
  std::atomic<double> time_s_{0.0};  // the controller's clock (the physics time)
  std::atomic<long> cycles_{0}, egm_sent_{0}, egm_received_{0}, egm_refused_{0};
  std::thread physics_, egm_receiver_, http_thread_;
  bool stopped_ = false;
};

}  // namespace testbed::virtual_peer::abb
