// The virtual IRC5 on loopback, driven by hand: HTTP requests written out as text over a TCP
// socket (the digest response computed here from RFC 2617's formula), EgmRobot datagrams read
// from a UDP socket playing the PC and EgmSensor answers built by the codec. What a robot
// running the project's RAPID module does: 401 with a Digest challenge, refused passwords,
// motors off until switched on, RAPID stopped until started, EGM streaming from the start with
// the sequence number counting up, targets followed, and the communication timeout.
#include <gtest/gtest.h>

#include <map>
#include <numbers>
#include <regex>
#include <thread>

#include "net/tcp.h"
#include "net/udp.h"
#include "protocols/egm/egm_codec.h"
#include "protocols/rws/digest.h"
#include "protocols/rws/rws_codec.h"
#include "runner/cell.h"
#include "virtual/abb/rws_logic.h"
#include "virtual/abb/virtual_abb_controller.h"

namespace testbed::virtual_peer::abb {
namespace {

namespace egm = protocols::egm;
using net::IoStatus;
using std::chrono::milliseconds;

hal::sim::SimCellSpec irb120_cell() {
  const scenario::LoadedScenario loaded =
      scenario::parse_scenario("name: t\ncell: irb120_fingerprint\n", "(test)");
  return runner::make_cell(loaded).sim_spec;
}

struct RawReply {
  int status = 0;
  std::multimap<std::string, std::string> headers;  // lower-case names
  std::string body;
};

// One HTTP/1.1 request as text, Connection: close, the reply read until the server closes.
RawReply http(std::uint16_t port, const std::string& method, const std::string& target,
              const std::string& headers = "", const std::string& body = "") {
  net::TcpStream s = net::TcpStream::connect("127.0.0.1", port, milliseconds(2000));
  std::string request = method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" + headers +
                        "Connection: close\r\n";
  if (method == "POST") {
    request += "Content-Type: application/x-www-form-urlencoded\r\nContent-Length: " +
               std::to_string(body.size()) + "\r\n";
  }
  request += "\r\n" + body;
  EXPECT_EQ(s.write_all(request, milliseconds(2000)), IoStatus::ok);
  std::string text;
  for (int i = 0; i < 1000; ++i) {
    char chunk[4096];
    std::size_t got = 0;
    if (s.read_some(chunk, sizeof chunk, got, milliseconds(2000)) != IoStatus::ok) break;
    text.append(chunk, got);
  }
  RawReply r;
  const std::size_t end = text.find("\r\n\r\n");
  if (end == std::string::npos) return r;
  std::istringstream head(text.substr(0, end));
  std::string line;
  std::getline(head, line);
  r.status = std::atoi(line.substr(line.find(' ') + 1).c_str());
  while (std::getline(head, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string name = line.substr(0, colon);
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    r.headers.emplace(name, line.substr(line.find_first_not_of(' ', colon + 1)));
  }
  r.body = text.substr(end + 4);
  return r;
}

std::string header(const RawReply& r, const std::string& name) {
  const auto it = r.headers.find(name);
  return it == r.headers.end() ? std::string() : it->second;
}

// The Authorization header for a challenge, computed by hand from RFC 2617's formula.
std::string authorization(const RawReply& challenge, const std::string& method,
                          const std::string& target, const std::string& password) {
  const std::regex nonce_re("nonce=\"([0-9a-f]+)\"");
  std::smatch m;
  const std::string h = header(challenge, "www-authenticate");
  EXPECT_TRUE(std::regex_search(h, m, nonce_re)) << h;
  const std::string nonce = m[1];
  const std::string response =
      protocols::rws::digest_response("Default User", "validusers@robapi.abb", password, method,
                                      target, nonce, "00000001", "c0ffee", "auth");
  return "Authorization: Digest username=\"Default User\", realm=\"validusers@robapi.abb\", "
         "nonce=\"" +
         nonce + "\", uri=\"" + target +
         "\", qop=auth, nc=00000001, cnonce=\"c0ffee\", response=\"" + response + "\"\r\n";
}

struct Fixture {
  net::UdpSocket pc = net::UdpSocket::bind("127.0.0.1", 0);
  std::unique_ptr<VirtualAbbController> robot;
  std::string cookie;

  explicit Fixture(std::vector<FaultEvent> faults = {}) {
    VirtualAbbOptions o;
    o.rws_port = 0;
    o.pc_port = pc.local_port();
    o.faults = std::move(faults);
    robot = std::make_unique<VirtualAbbController>(o, irb120_cell());
    robot->start();
  }
  // A session: challenge, then the right credentials; returns the cookie header line.
  void log_in() {
    const std::string target = "/rw/panel/ctrlstate?json=1";
    const RawReply c = http(robot->ports().rws, "GET", target);
    const RawReply ok =
        http(robot->ports().rws, "GET", target, authorization(c, "GET", target, "robotics"));
    ASSERT_EQ(ok.status, 200) << ok.body;
    cookie = "Cookie: ";
    for (auto [it, end] = ok.headers.equal_range("set-cookie"); it != end; ++it) {
      cookie += it->second.substr(0, it->second.find(';')) + "; ";
    }
    cookie += "\r\n";
  }
  RawReply call(const std::string& method, const std::string& target,
                const std::string& body = "") {
    return http(robot->ports().rws, method, target, cookie, body);
  }
  std::optional<egm::RobotMessage> receive(net::UdpEndpoint* from = nullptr) {
    std::uint8_t buf[2048];
    std::size_t got = 0;
    net::UdpEndpoint sender;
    if (pc.receive(buf, sizeof buf, got, sender, milliseconds(1000)) != IoStatus::ok) {
      return std::nullopt;
    }
    if (from) *from = sender;
    return egm::decode_robot(egm::ByteSpan(buf, got));
  }
};

TEST(VirtualAbb, RwsAnswersADigestChallengeAndRefusesAWrongPassword) {
  Fixture f;
  const std::string target = "/rw/panel/ctrlstate?json=1";
  const RawReply challenge = http(f.robot->ports().rws, "GET", target);
  EXPECT_EQ(challenge.status, 401);
  const std::string www = header(challenge, "www-authenticate");
  EXPECT_EQ(www.rfind("Digest ", 0), 0u) << www;
  EXPECT_NE(www.find("realm=\"validusers@robapi.abb\""), std::string::npos) << www;
  EXPECT_NE(www.find("qop=\"auth\""), std::string::npos) << www;
  // A wrong password: 401 again, and the controller's log says so.
  const RawReply wrong = http(f.robot->ports().rws, "GET", target,
                              authorization(challenge, "GET", target, "not robotics"));
  EXPECT_EQ(wrong.status, 401);
  EXPECT_EQ(f.robot->refused_logins(), 1);
  // A digest made for another request does not open this one.
  const RawReply other =
      http(f.robot->ports().rws, "GET", target,
           authorization(challenge, "GET", "/rw/panel/opmode?json=1", "robotics"));
  EXPECT_EQ(other.status, 401);
  // The right password: 200, the controller state in RWS 1.0's JSON, and a session cookie.
  const RawReply ok = http(f.robot->ports().rws, "GET", target,
                           authorization(challenge, "GET", target, "robotics"));
  ASSERT_EQ(ok.status, 200);
  EXPECT_EQ(protocols::rws::parse_controller_state(ok.body),
            protocols::rws::ControllerState::motoroff);
  EXPECT_NE(header(ok, "set-cookie").find("-http-session-="), std::string::npos);
}

TEST(VirtualAbb, StreamsEgmRobotOnceRapidRunsAndFollowsTheTargets) {
  Fixture f;
  f.log_in();
  // RAPID will not start with the motors off; nothing streams meanwhile.
  EXPECT_EQ(f.call("POST", "/rw/rapid/execution?action=start",
                   "regain=continue&execmode=continue&cycle=forever&condition=none&"
                   "stopatbp=disabled&alltaskbytsp=false")
                .status,
            403);
  EXPECT_FALSE(f.receive());
  EXPECT_EQ(f.call("POST", "/rw/panel/ctrlstate?action=setctrlstate", "ctrl-state=motoron").status,
            204);
  EXPECT_EQ(f.call("POST", "/rw/rapid/symbol/data/RAPID/T_ROB1/TestbedEGM/egm_sample_ms?action=set",
                   "value=8")
                .status,
            204);
  EXPECT_EQ(
      f.call("POST", "/rw/rapid/symbol/data/RAPID/T_ROB1/TestbedEGM/nope?action=set", "value=8")
          .status,
      400);
  ASSERT_EQ(f.call("POST", "/rw/rapid/execution?action=start",
                   "regain=continue&execmode=continue&cycle=forever&condition=none&"
                   "stopatbp=disabled&alltaskbytsp=false")
                .status,
            204);
  EXPECT_EQ(protocols::rws::parse_execution_state(f.call("GET", "/rw/rapid/execution?json=1").body),
            protocols::rws::ExecutionState::running);

  // EgmRobot at the PC's port, seqno counting up, 8 ms apart in the controller's time.
  net::UdpEndpoint robot_address;
  std::optional<egm::RobotMessage> first = f.receive(&robot_address);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->motor_state, egm::MotorState::on);
  EXPECT_EQ(first->rapid_state, egm::RapidState::running);
  EXPECT_EQ(first->mci_state, egm::MciState::running);
  EXPECT_TRUE(first->force_active);
  ASSERT_TRUE(first->tcp_position_m);
  std::uint32_t seq = first->seqno, tm = first->tm_ms;
  for (int i = 0; i < 20; ++i) {
    const auto m = f.receive();
    ASSERT_TRUE(m);
    EXPECT_EQ(m->seqno, seq + 1);
    EXPECT_EQ(m->tm_ms - tm, 8u);
    seq = m->seqno;
    tm = m->tm_ms;
    // Answer each with a hold at the first joints, so the communication timeout stays away.
    egm::SensorMessage hold;
    hold.seqno = m->seqno;
    hold.q_rad = first->q_rad;
    const egm::Bytes b = egm::encode(hold);
    f.pc.send_to(robot_address, b.data(), b.size());
  }
  // A target 0.05 rad away on joint 1: the arm gets there and EGM says it converged.
  egm::SensorMessage target;
  target.q_rad = first->q_rad;
  target.q_rad[0] += 0.05;
  bool converged = false;
  double q0 = 0.0;
  for (int i = 0; i < 200 && !converged; ++i) {
    const auto m = f.receive();
    ASSERT_TRUE(m);
    q0 = m->q_rad[0];
    converged = m->convergence_met && std::abs(q0 - target.q_rad[0]) < 0.5 * std::numbers::pi / 180;
    const egm::Bytes b = egm::encode(target);
    f.pc.send_to(robot_address, b.data(), b.size());
  }
  EXPECT_TRUE(converged) << q0 << " vs " << target.q_rad[0];
  EXPECT_NEAR(q0, target.q_rad[0], 0.01);

  // Silence from the PC: after the communication timeout RAPID stops (41822); EgmRobot says so.
  bool stopped = false;
  for (int i = 0; i < 400 && !stopped; ++i) {
    const auto m = f.receive();
    ASSERT_TRUE(m);
    stopped = m->rapid_state == egm::RapidState::stopped;
  }
  EXPECT_TRUE(stopped);
  bool logged = false;
  for (const std::string& line : f.robot->messages()) {
    if (line.find("41822") != std::string::npos) logged = true;
  }
  EXPECT_TRUE(logged);
  EXPECT_EQ(protocols::rws::parse_execution_state(f.call("GET", "/rw/rapid/execution?json=1").body),
            protocols::rws::ExecutionState::stopped);
}

TEST(VirtualAbb, MotorsOffFaultShowsInEgmRobot) {
  Fixture f({parse_fault("motors_off@0.2")});
  f.log_in();
  f.call("POST", "/rw/panel/ctrlstate?action=setctrlstate", "ctrl-state=motoron");
  ASSERT_EQ(f.call("POST", "/rw/rapid/execution?action=start",
                   "regain=continue&execmode=continue&cycle=forever&condition=none&"
                   "stopatbp=disabled&alltaskbytsp=false")
                .status,
            204);
  net::UdpEndpoint robot_address;
  bool off = false;
  for (int i = 0; i < 300 && !off; ++i) {
    const auto m = f.receive(&robot_address);
    ASSERT_TRUE(m);
    egm::SensorMessage hold;
    hold.q_rad = m->q_rad;
    const egm::Bytes b = egm::encode(hold);
    f.pc.send_to(robot_address, b.data(), b.size());
    off = m->motor_state == egm::MotorState::off;
    if (off) {
      EXPECT_EQ(m->rapid_state, egm::RapidState::stopped);
    }
  }
  EXPECT_TRUE(off);
  EXPECT_EQ(
      protocols::rws::parse_controller_state(f.call("GET", "/rw/panel/ctrlstate?json=1").body),
      protocols::rws::ControllerState::motoroff);
}

TEST(VirtualAbb, DroppedAndDelayedPacketsShowInTheStream) {
  Fixture f({parse_fault("drop@0.2:10"), parse_fault("delay@0.5:0.1")});
  f.log_in();
  f.call("POST", "/rw/panel/ctrlstate?action=setctrlstate", "ctrl-state=motoron");
  ASSERT_EQ(f.call("POST", "/rw/rapid/execution?action=start",
                   "regain=continue&execmode=continue&cycle=forever&condition=none&"
                   "stopatbp=disabled&alltaskbytsp=false")
                .status,
            204);
  net::UdpEndpoint robot_address;
  std::uint32_t newest = 0;
  bool gap_of_ten = false, overtaken = false;
  for (int i = 0; i < 300; ++i) {
    const auto m = f.receive(&robot_address);
    ASSERT_TRUE(m);
    egm::SensorMessage hold;
    hold.q_rad = m->q_rad;
    const egm::Bytes b = egm::encode(hold);
    f.pc.send_to(robot_address, b.data(), b.size());
    if (newest > 0 && m->seqno == newest + 11) gap_of_ten = true;
    if (m->seqno < newest) overtaken = true;  // the late one, after the ones sent on time
    newest = std::max(newest, m->seqno);
  }
  EXPECT_TRUE(gap_of_ten);
  EXPECT_TRUE(overtaken);
}

TEST(VirtualAbbRws, LogicWithoutSockets) {
  RwsLogic logic("Default User", "robotics");
  RwsControllerState state;
  state.variables["egm_sample_ms"] = "4";
  RwsEvent event;
  std::vector<std::string> log;
  HttpReply r = logic.handle({"GET", "/rw/panel/ctrlstate?json=1", "", "", ""}, state, event, log);
  ASSERT_EQ(r.status, 401);
  const auto challenge = protocols::rws::parse_www_authenticate(r.headers.at(0).second);
  ASSERT_TRUE(challenge);
  const std::string uri = "/rw/rapid/symbol/data/RAPID/T_ROB1/TestbedEGM/egm_sample_ms?json=1";
  const std::string resp =
      protocols::rws::digest_response("Default User", challenge->realm, "robotics", "GET", uri,
                                      challenge->nonce, "00000001", "ab", "auth");
  protocols::rws::DigestCredentials c{
      "Default User", challenge->realm, challenge->nonce, uri, resp, "auth", "00000001", "ab", "",
      "MD5"};
  r = logic.handle({"GET", uri, authorization_header(c), "", ""}, state, event, log);
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(protocols::rws::parse_rapid_variable(r.body), "4");
  // The nonce's digest replayed for another target is refused.
  r = logic.handle({"GET", "/rw/panel/opmode?json=1", authorization_header(c), "", ""}, state,
                   event, log);
  EXPECT_EQ(r.status, 401);
  EXPECT_EQ(logic.refused_logins(), 1);
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log.back().find("another request"), std::string::npos) << log.back();
}

}  // namespace
}  // namespace testbed::virtual_peer::abb
