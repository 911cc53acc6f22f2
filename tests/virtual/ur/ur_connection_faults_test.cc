// The `ur` backend's connection when the controller's RTDE stream goes bad: a malformed package
// is named as one, and the loop's clock is woken to read the fault (it is not left to time out
// and report the robot as gone quiet). The virtual controller serves the robot; a proxy on its
// RTDE port forwards whole packages until told to hold, then sends the bad one.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

#include "hal/realtime_clock.h"
#include "hal/ur/ur_connection.h"
#include "net/tcp.h"
#include "tests/virtual/ur/virtual_ur_fixture.h"
#include "virtual/ur/virtual_ur_controller.h"

namespace testbed::virtual_peer::ur {
namespace {
namespace connection_faults {  // named: the test files are compiled in unity batches

using net::IoStatus;
using net::TcpStream;
using std::chrono::milliseconds;

// One client, forwarded to `upstream`; controller-to-client traffic in whole RTDE packages so
// an injected package lands between two of them.
class RtdeProxy {
 public:
  explicit RtdeProxy(std::uint16_t upstream)
      : listener_(net::TcpListener::bind("127.0.0.1", 0)), upstream_(upstream) {
    thread_ = std::thread([this] { run(); });
  }
  ~RtdeProxy() {
    stop_ = true;
    thread_.join();
  }
  std::uint16_t port() const { return listener_.port(); }
  // Stops forwarding the controller's packages (those in flight still arrive).
  void hold() { held_ = true; }
  // Sends these bytes to the client (after hold()).
  void inject(std::vector<std::uint8_t> bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    injected_ = std::move(bytes);
  }

 private:
  void run() {
    auto client = listener_.accept(milliseconds(5000));
    if (!client) return;
    TcpStream up = TcpStream::connect("127.0.0.1", upstream_, milliseconds(2000));
    std::thread upward([&] {
      char chunk[4096];
      while (!stop_) {
        std::size_t got = 0;
        const IoStatus s = client->read_some(chunk, sizeof chunk, got, milliseconds(20));
        if (s == IoStatus::timeout) continue;
        if (s != IoStatus::ok || up.write_all(chunk, got, milliseconds(1000)) != IoStatus::ok) {
          break;
        }
      }
    });
    while (!stop_) {
      if (held_) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!injected_.empty()) {
          client->write_all(injected_.data(), injected_.size(), milliseconds(1000));
          injected_.clear();
        }
        std::this_thread::sleep_for(milliseconds(5));
        continue;
      }
      std::uint8_t header[3];
      std::size_t got = 0;
      const IoStatus s = up.read_some(header, 3, got, milliseconds(20));
      if (s == IoStatus::timeout) continue;
      if (s != IoStatus::ok) break;
      if (got < 3 && up.read_exact(header + got, 3 - got, milliseconds(1000)) != IoStatus::ok) {
        break;
      }
      std::vector<std::uint8_t> package(header, header + 3);
      package.resize(std::max<std::size_t>(3, (std::size_t{header[0]} << 8) | header[1]));
      if (package.size() > 3 && up.read_exact(package.data() + 3, package.size() - 3,
                                              milliseconds(1000)) != IoStatus::ok) {
        break;
      }
      if (client->write_all(package.data(), package.size(), milliseconds(1000)) != IoStatus::ok) {
        break;
      }
    }
    stop_ = true;
    upward.join();
  }

  net::TcpListener listener_;
  std::uint16_t upstream_;
  std::atomic<bool> stop_{false}, held_{false};
  std::mutex mutex_;
  std::vector<std::uint8_t> injected_;
  std::thread thread_;
};

TEST(UrConnectionFaults, AMalformedPackageIsNamedAndWakesTheLoop) {
  VirtualUrController robot(test::free_ports(false), test::ur5_cell());
  robot.start();
  RtdeProxy proxy(robot.ports().rtde);
  hal::ur::UrOptions o;
  o.host = "127.0.0.1";
  o.rtde_port = proxy.port();
  o.dashboard_port = robot.ports().dashboard;
  o.script_port = robot.ports().secondary;
  o.control_period_s = 0.008;
  o.robot_watchdog_s = 2.0;  // a slow (sanitized) build must not trip it first
  o.connect_timeout_s = 5.0;
  auto signal = std::make_shared<hal::PacketSignal>();
  hal::ur::UrConnection connection("arm", o, signal);
  const hal::Result opened = connection.open();
  ASSERT_TRUE(opened) << opened.message;
  ASSERT_GT(signal->sequence(), 0u);

  proxy.hold();
  std::this_thread::sleep_for(milliseconds(200));  // what was in flight has been received
  const std::uint64_t before = signal->sequence();
  ASSERT_TRUE(connection.fault().empty()) << connection.fault();
  proxy.inject({0, 4, 0xEE, 0});  // type 0xEE: no RTDE package has it

  // The loop's clock waits on this signal: it must wake (well before a watchdog would fire)
  // and find the fault named for what it is.
  EXPECT_GT(signal->wait_newer(before, std::chrono::seconds(2)), before)
      << "the clock was not woken: the loop would report the robot as gone quiet";
  const std::string fault = connection.fault();
  EXPECT_NE(fault.find("malformed RTDE package"), std::string::npos) << fault;
  EXPECT_NE(fault.find("unknown type 238"), std::string::npos) << fault;
  EXPECT_EQ(fault.find("lost"), std::string::npos) << fault;
  connection.close();
}

}  // namespace connection_faults
}  // namespace
}  // namespace testbed::virtual_peer::ur
