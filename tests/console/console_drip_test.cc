// Slow clients cannot take the console (issue 27, item 4): connections that send their request
// a byte at a time hold none of the server's workers, the operator's Stop is answered while
// they drip, and the server closes each of them at its request deadline. Loopback only, a free
// port, every wait bounded.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "console/console_server.h"
#include "tests/console/hold_scenario.h"

namespace testbed::console {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

// A loopback connection to `port`, or -1.
int connect_loopback(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// True once the peer has closed (end of stream or reset); reads and drops what it sent.
bool peer_closed(int fd) {
  char buffer[512];
  for (int i = 0; i < 64; ++i) {
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, MSG_DONTWAIT);
    if (n == 0) return true;
    if (n < 0) return errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR;
  }
  return false;
}

// Connections that each send the start of a Stop request, then one more byte every `period`,
// never finishing it (the Slowloris pattern), until the server closes them or `limit`: half of
// them drip a header line, half the body their complete head announced.
class Drippers {
 public:
  Drippers(int port, int count, std::chrono::milliseconds period, std::chrono::seconds limit) {
    const std::string start = "POST /api/stop HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port);
    const std::string header_drip = start + "\r\nX-Drip: ";
    const std::string body_drip = start + "\r\nContent-Length: 1000\r\n\r\n{";
    for (int i = 0; i < count; ++i) {
      const int fd = connect_loopback(port);
      const std::string& head = i % 2 == 0 ? header_drip : body_drip;
      if (fd >= 0) ::send(fd, head.data(), head.size(), MSG_NOSIGNAL);
      fds_.push_back(fd);
      closed_after_s_.push_back(-1.0);
    }
    thread_ = std::thread([this, period, limit] { drip(period, limit); });
  }
  ~Drippers() {
    finish();
    for (int fd : fds_) {
      if (fd >= 0) ::close(fd);
    }
  }
  // Waits for the dripping to end (every connection closed by the server, or the limit).
  void finish() {
    if (thread_.joinable()) thread_.join();
  }
  int connected() const {
    int n = 0;
    for (int fd : fds_) n += fd >= 0;
    return n;
  }
  // Seconds from the start until the server closed each connection; -1: still open.
  const std::vector<double>& closed_after_s() const { return closed_after_s_; }

 private:
  void drip(std::chrono::milliseconds period, std::chrono::seconds limit) {
    const auto start = Clock::now();
    while (Clock::now() - start < limit) {
      bool any_open = false;
      for (std::size_t i = 0; i < fds_.size(); ++i) {
        if (fds_[i] < 0 || closed_after_s_[i] >= 0) continue;
        const char byte = 'a';
        if (peer_closed(fds_[i]) || ::send(fds_[i], &byte, 1, MSG_NOSIGNAL | MSG_DONTWAIT) < 0) {
          closed_after_s_[i] = std::chrono::duration<double>(Clock::now() - start).count();
          continue;
        }
        any_open = true;
      }
      if (!any_open) return;
      std::this_thread::sleep_for(period);
    }
  }

  std::vector<int> fds_;
  std::vector<double> closed_after_s_;
  std::thread thread_;
};

class ConsoleDripTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("console_drip_test_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "scenarios");
    // A hold on mock devices (the arm streams in real time): it lasts until stopped.
    std::ofstream(root_ / "scenarios" / "console_hold.yaml")
        << console_test::hold_yaml("console_hold", 40);
    ConsoleOptions o;
    o.port = 0;
    o.scenarios_dir = root_ / "scenarios";
    o.runs_dir = root_ / "runs";
    o.testbed_binary = TESTBED_BINARY;
    o.stop_grace_s = 20.0;
    o.request_deadline_s = kRequestDeadlineS;
    server_ = std::make_unique<ConsoleServer>(o);
    port_ = server_->bind();
    thread_ = std::thread([this] { server_->serve(); });
  }
  void TearDown() override {
    server_->stop();
    if (thread_.joinable()) thread_.join();
    server_.reset();
    fs::remove_all(root_);
  }
  std::unique_ptr<httplib::Client> client() const {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", port_);
    c->set_connection_timeout(5, 0);
    c->set_read_timeout(10, 0);  // the old server never answered while the drippers dripped
    return c;
  }

  static constexpr double kRequestDeadlineS = 3.0;
  fs::path root_;
  std::unique_ptr<ConsoleServer> server_;
  int port_ = 0;
  std::thread thread_;
};

TEST_F(ConsoleDripTest, StopIsAnsweredWhileTwentyFourConnectionsDripAndTheServerClosesThem) {
  auto c = client();
  const httplib::Headers token{{"X-Testbed-Token", server_->token()}};
  auto start = c->Post("/api/run", token, R"({"scenario": "console_hold"})", "application/json");
  ASSERT_TRUE(start);
  ASSERT_EQ(start->status, 202) << start->body;

  // 24 drippers: more than the 16 workers the server had, a byte each every 300 ms (each byte
  // used to restart the old per-read timeout of 5 s, so they held their workers for ever).
  Drippers drippers(port_, 24, std::chrono::milliseconds(300), std::chrono::seconds(30));
  ASSERT_EQ(drippers.connected(), 24);
  std::this_thread::sleep_for(std::chrono::seconds(1));  // every dripper accepted and dripping

  const auto asked = Clock::now();
  auto status = c->Get("/api/status");
  ASSERT_TRUE(status) << "the console did not answer while 24 connections dripped";
  EXPECT_EQ(status->status, 200);
  EXPECT_EQ(json::parse(status->body)["state"], "running");
  auto stop = c->Post("/api/stop", token, "{}", "application/json");
  ASSERT_TRUE(stop) << "Stop was not answered while 24 connections dripped";
  EXPECT_EQ(stop->status, 202) << stop->body;
  std::printf("status and stop answered in %.3f s with 24 drippers\n",
              std::chrono::duration<double>(Clock::now() - asked).count());

  // The run ends the way Ctrl-C ends it, while the drippers are still connected.
  json end = json::object();
  for (int i = 0; i < 600 && end.value("state", "") != "ended"; ++i) {
    auto s = c->Get("/api/status");
    if (s && s->status == 200) end = json::parse(s->body);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_EQ(end.value("state", ""), "ended");
  EXPECT_EQ(end["run"]["exit_code"], 130);

  // Each dripper is closed by the server once its request deadline (3 s from its connection)
  // has passed; 30 s is the bound of the dripping, far above any loaded machine's delay.
  drippers.finish();
  double last_s = 0;
  for (double s : drippers.closed_after_s()) {
    EXPECT_GE(s, 0.0) << "a dripping connection was never closed";
    last_s = std::max(last_s, s);
  }
  std::printf("the last dripper was closed %.2f s after the dripping began\n", last_s);
}

}  // namespace
}  // namespace testbed::console
