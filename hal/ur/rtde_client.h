#pragma once
// The client end of RTDE (UR's RTDE guide): protocol version 2 with a fallback to 1, the
// controller's version, an output recipe at a chosen rate, input recipes, start and pause,
// input packages out and output packages in. The setup calls are request/reply and bounded by
// a timeout; text messages that arrive meanwhile are kept for the log. Errors are UrError with
// the cause in words (a name the controller does not know, an input another client owns).
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "net/tcp.h"
#include "protocols/rtde/rtde_codec.h"

namespace testbed::hal::ur {

class UrError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The controller's bytes are not RTDE (a package that does not decode): the link is up but out
// of step, which is not the same fault as a link that went quiet or was lost.
class RtdeMalformedError : public UrError {
 public:
  using UrError::UrError;
};

class RtdeClient {
 public:
  // Connects and negotiates the protocol (2, else 1); throws UrError.
  void connect(const std::string& host, std::uint16_t port, std::chrono::milliseconds timeout);
  int protocol_version() const { return protocol_version_; }
  protocols::rtde::ControllerVersion controller_version();
  protocols::rtde::Recipe setup_outputs(const std::vector<std::string>& names, double frequency_hz);
  protocols::rtde::Recipe setup_inputs(const std::vector<std::string>& names);
  void start();
  void pause();
  // Thread-safe: the control thread sends while the receive thread reads.
  bool send_inputs(const protocols::rtde::Recipe& recipe,
                   const std::vector<protocols::rtde::Value>& values);
  // The next package (receive thread); nullopt on timeout; throws UrError when the link is
  // gone, RtdeMalformedError when the stream is malformed.
  std::optional<protocols::rtde::Package> receive(std::chrono::milliseconds timeout);
  // Text messages received so far (taken: each is returned once).
  std::vector<std::string> take_messages();
  void close();
  void shutdown() { stream_.shutdown(); }
  const std::string& address() const { return address_; }

 private:
  protocols::rtde::Package request(const protocols::rtde::Bytes& package,
                                   protocols::rtde::PackageType reply_type);
  void send(const protocols::rtde::Bytes& package);
  void keep_message(const protocols::rtde::Package& p);

  net::TcpStream stream_;
  std::string address_;
  std::chrono::milliseconds timeout_{2000};
  int protocol_version_ = 2;
  std::mutex write_mutex_;
  std::mutex messages_mutex_;
  std::vector<std::string> messages_;
};

}  // namespace testbed::hal::ur
