#pragma once
// The client end of UR's dashboard server (TCP 29999): one command line out, one reply line
// back, each bounded by a timeout. connect() checks the welcome line, so a port that is not a
// UR dashboard is named as such instead of hanging on a reply that never comes.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "net/tcp.h"

namespace testbed::hal::ur {

class DashboardClient {
 public:
  // Throws UrError (refused, timed out, not a dashboard server).
  void connect(const std::string& host, std::uint16_t port, std::chrono::milliseconds timeout);
  // The reply line; throws UrError when the link fails.
  std::string command(const std::string& line);
  bool connected() const { return stream_.is_open(); }
  void close();

 private:
  net::TcpStream stream_;
  std::unique_ptr<net::LineReader> lines_;
  std::string address_;
  std::chrono::milliseconds timeout_{2000};
};

}  // namespace testbed::hal::ur
