#include "hal/ur/dashboard_client.h"

#include <fmt/format.h>

#include "hal/ur/rtde_client.h"
#include "protocols/dashboard/replies.h"

namespace testbed::hal::ur {

void DashboardClient::connect(const std::string& host, std::uint16_t port,
                              std::chrono::milliseconds timeout) {
  address_ = fmt::format("{}:{}", host, port);
  timeout_ = timeout;
  try {
    stream_ = net::TcpStream::connect(host, port, timeout);
  } catch (const net::NetError& e) {
    throw UrError(fmt::format("dashboard {}", e.what()));
  }
  lines_ = std::make_unique<net::LineReader>(stream_);
  std::string welcome;
  const net::IoStatus s = lines_->read_line(welcome, timeout);
  if (s != net::IoStatus::ok ||
      welcome.rfind(std::string(protocols::dashboard::kWelcomeLine), 0) != 0) {
    close();
    throw UrError(fmt::format("dashboard {}: no UR dashboard welcome line ({}{}{})", address_,
                              s == net::IoStatus::ok ? "got '" : net::to_string(s),
                              s == net::IoStatus::ok ? welcome.substr(0, 60) : "",
                              s == net::IoStatus::ok ? "'" : ""));
  }
}

std::string DashboardClient::command(const std::string& line) {
  if (!stream_.is_open()) throw UrError(fmt::format("dashboard {}: not connected", address_));
  if (const net::IoStatus s = stream_.write_all(line + "\n", timeout_); s != net::IoStatus::ok) {
    throw UrError(fmt::format("dashboard {}: '{}': {}", address_, line, net::to_string(s)));
  }
  std::string reply;
  if (const net::IoStatus s = lines_->read_line(reply, timeout_); s != net::IoStatus::ok) {
    throw UrError(
        fmt::format("dashboard {}: no reply to '{}': {}", address_, line, net::to_string(s)));
  }
  return reply;
}

void DashboardClient::close() {
  lines_.reset();
  stream_.close();
}

}  // namespace testbed::hal::ur
