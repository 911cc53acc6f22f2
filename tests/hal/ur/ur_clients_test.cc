// The ur backend's clients against hand-made peers on loopback: a controller that speaks
// neither RTDE version, a port that is not a dashboard, and the bytes the client puts on the
// wire for a protocol-2 handshake (checked against UR's guide, not against our own server).
#include <gtest/gtest.h>

#include <thread>

#include "hal/ur/dashboard_client.h"
#include "hal/ur/rtde_client.h"
#include "net/tcp.h"

namespace testbed::hal::ur {
namespace {

using net::IoStatus;
using std::chrono::milliseconds;

// A one-connection peer that runs `serve` on the accepted stream in its own thread.
class FakePeer {
 public:
  explicit FakePeer(std::function<void(net::TcpStream&)> serve)
      : listener_(net::TcpListener::bind("127.0.0.1", 0)) {
    thread_ = std::thread([this, serve] {
      auto s = listener_.accept(milliseconds(3000));
      if (s) serve(*s);
    });
  }
  ~FakePeer() { thread_.join(); }
  std::uint16_t port() const { return listener_.port(); }

 private:
  net::TcpListener listener_;
  std::thread thread_;
};

std::vector<std::uint8_t> read_n(net::TcpStream& s, std::size_t n) {
  std::vector<std::uint8_t> b(n);
  if (s.read_exact(b.data(), n, milliseconds(2000)) != IoStatus::ok) b.clear();
  return b;
}

TEST(RtdeClient, SendsVersion2ThenFallsBackTo1AndSaysWhenNeitherIsAccepted) {
  std::vector<std::uint8_t> first, second;
  FakePeer peer([&](net::TcpStream& s) {
    first = read_n(s, 5);
    const std::uint8_t refuse[] = {0, 4, 'V', 0};
    s.write_all(refuse, 4, milliseconds(1000));
    second = read_n(s, 5);
    s.write_all(refuse, 4, milliseconds(1000));
  });
  RtdeClient client;
  try {
    client.connect("127.0.0.1", peer.port(), milliseconds(2000));
    FAIL() << "connected to a controller that refused both versions";
  } catch (const UrError& e) {
    EXPECT_NE(std::string(e.what()).find("neither protocol version 2 nor 1"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(first, (std::vector<std::uint8_t>{0, 5, 'V', 0, 2}));
  EXPECT_EQ(second, (std::vector<std::uint8_t>{0, 5, 'V', 0, 1}));
}

TEST(RtdeClient, APeerThatNeverAnswersIsATimeoutNotAHang) {
  FakePeer peer([](net::TcpStream& s) {
    read_n(s, 5);
    std::this_thread::sleep_for(milliseconds(600));
  });
  RtdeClient client;
  try {
    client.connect("127.0.0.1", peer.port(), milliseconds(300));
    FAIL();
  } catch (const UrError& e) {
    EXPECT_NE(std::string(e.what()).find("no reply"), std::string::npos) << e.what();
  }
}

TEST(RtdeClient, AVersion1ControllerGetsRecipesWithoutFrequencyOrId) {
  std::vector<std::uint8_t> setup;
  FakePeer peer([&](net::TcpStream& s) {
    read_n(s, 5);
    const std::uint8_t refuse[] = {0, 4, 'V', 0};
    s.write_all(refuse, 4, milliseconds(1000));
    read_n(s, 5);
    const std::uint8_t accept[] = {0, 4, 'V', 1};
    s.write_all(accept, 4, milliseconds(1000));
    setup = read_n(s, 3 + 9);  // "timestamp", no frequency in v1
    const std::string types = "DOUBLE";
    std::vector<std::uint8_t> reply = {0, static_cast<std::uint8_t>(3 + types.size()), 'O'};
    reply.insert(reply.end(), types.begin(), types.end());
    s.write_all(reply.data(), reply.size(), milliseconds(1000));
  });
  RtdeClient client;
  client.connect("127.0.0.1", peer.port(), milliseconds(2000));
  EXPECT_EQ(client.protocol_version(), 1);
  const protocols::rtde::Recipe r = client.setup_outputs({"timestamp"}, 125.0);
  EXPECT_EQ(r.types, (std::vector<protocols::rtde::FieldType>{protocols::rtde::FieldType::DOUBLE}));
  std::vector<std::uint8_t> want = {0, 12, 'O'};
  for (const char c : std::string("timestamp")) want.push_back(static_cast<std::uint8_t>(c));
  EXPECT_EQ(setup, want);
}

TEST(DashboardClient, APortThatIsNotADashboardIsNamed) {
  FakePeer peer(
      [](net::TcpStream& s) { s.write_all("SSH-2.0-OpenSSH_9.2\n", milliseconds(1000)); });
  DashboardClient d;
  try {
    d.connect("127.0.0.1", peer.port(), milliseconds(2000));
    FAIL();
  } catch (const UrError& e) {
    EXPECT_NE(std::string(e.what()).find("no UR dashboard welcome line"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("SSH-2.0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace testbed::hal::ur
