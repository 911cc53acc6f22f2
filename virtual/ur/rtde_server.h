#pragma once
// The RTDE interface of the virtual controller (TCP 30004): one session per client, as UR's
// RTDE guide describes the controller side. Protocol version 1 or 2 (anything else refused),
// the URControl version of the reported generation, output recipes at any divisor of the
// controller rate up to its maximum (125 Hz CB3, 500 Hz e-Series; a faster request is refused),
// NOT_FOUND for names the controller does not have, IN_USE for an input another client owns,
// start/pause, and text messages for what it refuses. A session ends when its client's socket
// closes, when a package is malformed or not complete within its deadline, or when the
// controller stops serving; its inputs are released as it ends, for the next client.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "net/tcp.h"
#include "protocols/rtde/rtde_codec.h"
#include "virtual/ur/controller_snapshot.h"

namespace testbed::virtual_peer::ur {

// What a session needs from the controller.
class RtdeHost {
 public:
  virtual ~RtdeHost() = default;
  virtual protocols::rtde::ControllerVersion controller_version() const = 0;
  virtual double controller_rate_hz() const = 0;  // its cycle: the maximum output rate
  // Blocks until a cycle newer than `seen` (false on timeout or when the controller stops).
  virtual bool wait_cycle(std::uint64_t& seen, ControllerSnapshot& out,
                          std::chrono::milliseconds timeout) = 0;
  // Claims the inputs for a session; per name "" (granted) or "IN_USE".
  virtual std::vector<std::string> claim_inputs(int session,
                                                const std::vector<std::string>& names) = 0;
  virtual void release_inputs(int session) = 0;
  virtual void write_inputs(const std::vector<std::string>& names,
                            const std::vector<protocols::rtde::Value>& values) = 0;
  // Faults that act on the stream: packets to drop, a delay before the next one, a cut.
  virtual bool take_dropped_packet() = 0;
  virtual double take_packet_delay_s() = 0;
  // False once the controller stops, or cuts its links (the disconnect fault): sessions end.
  virtual bool serving() const = 0;
  virtual void log(const std::string& line) = 0;
};

class RtdeSession {
 public:
  RtdeSession(int id, net::TcpStream stream, RtdeHost& host);
  RtdeSession(const RtdeSession&) = delete;
  RtdeSession& operator=(const RtdeSession&) = delete;
  // Serves the client on the calling thread (its output stream on a second one) until the
  // session ends; then the streamer is joined and the client's inputs are released.
  void run();

 private:
  void read_loop();
  bool read_package(protocols::rtde::Bytes& bytes);  // false: the session ends
  void stream_loop();
  void handle(const protocols::rtde::Package& package);
  void send(const protocols::rtde::Bytes& package);
  void refuse(const std::string& message);

  int id_;
  net::TcpStream stream_;
  RtdeHost& host_;
  std::mutex write_mutex_;
  std::mutex recipe_mutex_;
  int protocol_version_ = 1;
  bool output_configured_ = false;
  protocols::rtde::Recipe output_recipe_;
  int output_divisor_ = 1;
  std::vector<protocols::rtde::Recipe> input_recipes_;  // by id - 1
  std::atomic<bool> streaming_{false};
  std::atomic<bool> running_{false};
  std::thread streamer_;
};

}  // namespace testbed::virtual_peer::ur
