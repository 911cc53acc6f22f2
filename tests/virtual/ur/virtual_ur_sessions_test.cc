// The virtual UR controller over many clients (issue 27): a client's session is reaped when its
// socket closes (its RTDE inputs free for the next client), the controller serves any number
// of connections over its lifetime with a bound on live ones only, and what a client sends
// never makes it into controller_log.txt as raw bytes or runs as a script it did not send.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hal/ur/rtde_client.h"
#include "net/tcp.h"
#include "protocols/urscript/control_program.h"
#include "tests/virtual/ur/virtual_ur_fixture.h"
#include "virtual/ur/virtual_ur_controller.h"

namespace testbed::virtual_peer::ur {
namespace {
namespace sessions {  // named: the test files are compiled in unity batches

using net::IoStatus;
using net::TcpStream;
using std::chrono::milliseconds;
using test::connect;
using test::free_ports;
using test::ur5_cell;

// Polls `done` every 20 ms, at most `tries` times; true once it holds.
template <class Predicate>
bool eventually(Predicate done, int tries = 250) {
  for (int i = 0; i < tries; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(milliseconds(20));
  }
  return done();
}

// One short exchange on each kind of port, as a client that comes, asks and leaves: true when
// the controller answered (it served the connection).
bool served_once(const VirtualUrPorts& p, int k) {
  try {
    switch (k % 4) {
      case 0: {  // RTDE: protocol version 2 accepted
        TcpStream s = connect(p.rtde);
        const std::uint8_t v2[] = {0, 5, 'V', 0, 2};
        std::uint8_t reply[4] = {};
        return s.write_all(v2, sizeof v2, milliseconds(2000)) == IoStatus::ok &&
               s.read_exact(reply, 4, milliseconds(2000)) == IoStatus::ok && reply[2] == 'V' &&
               reply[3] == 1;
      }
      case 1: {  // dashboard: the welcome line
        TcpStream s = connect(p.dashboard);
        net::LineReader lines(s);
        std::string line;
        return lines.read_line(line, milliseconds(2000)) == IoStatus::ok &&
               line == "Connected: Universal Robots Dashboard Server";
      }
      default: {  // primary, secondary: the version message's size field first
        TcpStream s = connect(k % 4 == 2 ? p.primary : p.secondary);
        std::uint8_t size[4];
        return s.read_exact(size, 4, milliseconds(2000)) == IoStatus::ok;
      }
    }
  } catch (const net::NetError&) {
    return false;
  }
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("testbed_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(VirtualUrSessions, TheSecondClientGetsTheRegistersAfterTheFirstLeaves) {
  VirtualUrController c(free_ports(), ur5_cell());
  c.start();
  const std::vector<std::string> registers = {"input_int_register_24", "input_double_register_24"};
  hal::ur::RtdeClient second;
  {
    hal::ur::RtdeClient first;
    first.connect("127.0.0.1", c.ports().rtde, milliseconds(2000));
    ASSERT_EQ(first.setup_inputs(registers).id, 1);
    second.connect("127.0.0.1", c.ports().rtde, milliseconds(2000));
    // While the first is connected they are its own.
    EXPECT_THROW(second.setup_inputs(registers), hal::ur::UrError);
    first.close();
  }
  // The first's socket is closed: its session ends and frees them (a bounded wait, as the
  // session notices the close within its poll period).
  std::string refusal;
  const bool granted = eventually([&] {
    try {
      return second.setup_inputs(registers).id == 1;
    } catch (const hal::ur::UrError& e) {
      refusal = e.what();
      return false;
    }
  });
  EXPECT_TRUE(granted) << "still refused: " << refusal;
  // Only the second's session is left.
  EXPECT_TRUE(eventually([&] { return c.live_connections() == 1; })) << c.live_connections();
}

TEST(VirtualUrSessions, ServesEveryConnectionLongAfterTheFirst256) {
  VirtualUrController c(free_ports(), ur5_cell());
  c.start();
  // 400 clients one after the other over the four ports (100 each), each served and gone.
  int unserved = 0, first_unserved = -1;
  for (int k = 0; k < 400; ++k) {
    if (!served_once(c.ports(), k)) {
      if (first_unserved < 0) first_unserved = k;
      ++unserved;
    }
  }
  EXPECT_EQ(unserved, 0) << "the first unserved was connection " << first_unserved;
  EXPECT_EQ(c.connections_refused(), 0);
  // The project's own RTDE client and a dashboard client are still served afterwards.
  hal::ur::RtdeClient client;
  client.connect("127.0.0.1", c.ports().rtde, milliseconds(2000));
  EXPECT_EQ(client.controller_version().major, 5u);
  EXPECT_TRUE(served_once(c.ports(), 1));
  client.close();
  // Every one of them was reaped: nothing is left running for clients that left.
  EXPECT_TRUE(eventually([&] { return c.live_connections() == 0; })) << c.live_connections();
}

TEST(VirtualUrSessions, TheBoundIsOnLiveConnectionsOnly) {
  VirtualUrOptions o = free_ports();
  o.max_connections_per_port = 3;
  VirtualUrController c(o, ur5_cell());
  c.start();
  std::vector<TcpStream> held;
  for (int i = 0; i < 3; ++i) {
    held.push_back(connect(c.ports().dashboard));
    std::uint8_t byte;
    ASSERT_EQ(held.back().read_exact(&byte, 1, milliseconds(2000)), IoStatus::ok) << i;
  }
  // A fourth while three are live: closed without a byte.
  {
    TcpStream extra = connect(c.ports().dashboard);
    std::uint8_t byte;
    EXPECT_EQ(extra.read_exact(&byte, 1, milliseconds(2000)), IoStatus::closed);
  }
  EXPECT_TRUE(eventually([&] { return c.connections_refused() == 1; })) << c.connections_refused();
  // Other ports have their own bound.
  EXPECT_TRUE(served_once(c.ports(), 0));
  // One leaves: the next client is served.
  held.erase(held.begin());
  EXPECT_TRUE(eventually([&] { return served_once(c.ports(), 1); }, 50));
}

// Sends `bytes` one every 100 ms (a request that never completes), reading what comes back;
// true when the controller closes the connection within 100 bytes (10 s).
bool closed_while_dripping(std::uint16_t port, const std::string& bytes) {
  TcpStream s = connect(port);
  for (int i = 0; i < 100; ++i) {
    const char byte = bytes[static_cast<std::size_t>(i) % bytes.size()];
    if (s.write_all(&byte, 1, milliseconds(1000)) != IoStatus::ok) return true;
    char sink[4096];
    std::size_t got = 0;
    for (IoStatus r = IoStatus::ok; r == IoStatus::ok;) {
      r = s.read_some(sink, sizeof sink, got, milliseconds(100));
      if (r == IoStatus::closed || r == IoStatus::error) return true;
    }
  }
  return false;
}

TEST(VirtualUrSessions, ARequestHasADeadlineNotEachByte) {
  VirtualUrController c(free_ports(), ur5_cell());
  c.start();
  // A dashboard command that never ends (2 s from its first byte), an RTDE package whose size
  // field promises 200 bytes (1 s).
  EXPECT_TRUE(closed_while_dripping(c.ports().dashboard, "robotmode"));
  EXPECT_TRUE(closed_while_dripping(c.ports().rtde, std::string("\x00\xc8\x55", 3) + "abcdefgh"));
  EXPECT_TRUE(eventually([&] { return c.live_connections() == 0; })) << c.live_connections();
}

TEST(VirtualUrSessions, TheControllerLogHoldsPrintableTextOnly) {
  const auto out = fresh_dir("virtual_ur_printable_log");
  VirtualUrOptions o = free_ports();
  o.out_dir = out;
  VirtualUrController c(o, ur5_cell());
  c.start();
  {
    TcpStream s = connect(c.ports().dashboard);
    net::LineReader lines(s);
    std::string line;
    ASSERT_EQ(lines.read_line(line, milliseconds(2000)), IoStatus::ok);
    const char command[] = "robot\x01mode\xff\x1b[2J\0x\n";  // a NUL, a terminal escape
    ASSERT_EQ(s.write_all(command, sizeof command - 1, milliseconds(1000)), IoStatus::ok);
    ASSERT_EQ(lines.read_line(line, milliseconds(2000)), IoStatus::ok);
  }
  {
    TcpStream s = connect(c.ports().secondary);
    const char script[] = "\x7f\x80\x81 not a script\r\n";
    ASSERT_EQ(s.write_all(script, sizeof script - 1, milliseconds(1000)), IoStatus::ok);
  }
  ASSERT_TRUE(eventually([&] { return c.scripts_ignored() == 1; }));
  c.stop();
  const std::string log = read_all(out / "controller_log.txt");
  ASSERT_FALSE(log.empty());
  for (std::size_t i = 0; i < log.size(); ++i) {
    const auto b = static_cast<unsigned char>(log[i]);
    ASSERT_TRUE(b == '\n' || (b >= 0x20 && b < 0x7f))
        << "byte " << int{b} << " at " << i << " in:\n"
        << log;
  }
  // The bytes can still be read back from the escapes.
  EXPECT_NE(log.find("robot\\x01mode\\xff\\x1b[2J\\x00x"), std::string::npos) << log;
  EXPECT_NE(log.find("\\x7f\\x80\\x81 not a script\\x0d"), std::string::npos) << log;
  std::filesystem::remove_all(out);
}

TEST(VirtualUrSessions, AScriptOverOneMebibyteIsRefusedWholeNotRunInParts) {
  VirtualUrController c(free_ports(), ur5_cell());
  c.start();
  // 1 MiB of comments, then the testbed control program: its tail alone would be a program.
  std::string script;
  while (script.size() < (1u << 20)) script += "# padding, padding, padding, padding\n";
  script += protocols::urscript::control_program({0.1, 4.0});
  {
    TcpStream s = connect(c.ports().secondary);
    ASSERT_EQ(s.write_all(script, milliseconds(5000)), IoStatus::ok);
    // Refused as soon as it passes the limit; the rest of the connection is discarded, so no
    // pause of the sender can make its tail a script. (Kept open until it is refused: a socket
    // closed with the robot state it never read unsent is reset, and the kernel drops what it
    // had not yet sent.)
    ASSERT_TRUE(eventually([&] { return c.scripts_refused() == 1; }))
        << "refused " << c.scripts_refused() << ", run " << c.scripts_run() << ", ignored "
        << c.scripts_ignored();
  }
  std::this_thread::sleep_for(milliseconds(300));  // hung up: nothing of it runs now either
  EXPECT_EQ(c.scripts_run(), 0);
  EXPECT_EQ(c.scripts_ignored(), 0);
  // The port takes the next script as usual.
  {
    TcpStream s = connect(c.ports().secondary);
    ASSERT_EQ(s.write_all(protocols::urscript::control_program({0.1, 4.0}), milliseconds(1000)),
              IoStatus::ok);
  }
  EXPECT_TRUE(eventually([&] { return c.scripts_run() == 1; }));
  EXPECT_EQ(c.scripts_refused(), 1);
}

}  // namespace sessions
}  // namespace
}  // namespace testbed::virtual_peer::ur
