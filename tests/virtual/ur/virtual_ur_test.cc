// The virtual UR controller on loopback, driven from hand-made bytes (as a third-party client
// would send them) and from the project's own RTDE client: what a robot answers, byte for
// byte where UR's guide fixes the bytes.
#include <gtest/gtest.h>

#include <thread>

#include "hal/ur/rtde_client.h"
#include "net/tcp.h"
#include "protocols/dashboard/replies.h"
#include "protocols/primary/package.h"
#include "protocols/primary/version_message.h"
#include "protocols/rtde/rtde_codec.h"
#include "runner/cell.h"
#include "tests/virtual/ur/virtual_ur_fixture.h"
#include "virtual/ur/virtual_ur_controller.h"

namespace testbed::virtual_peer::ur {
namespace {

namespace rtde = protocols::rtde;
using net::IoStatus;
using net::TcpStream;
using std::chrono::milliseconds;
using test::connect;
using test::free_ports;
using test::ur5_cell;

rtde::Bytes bytes(std::initializer_list<int> list) {
  rtde::Bytes b;
  for (const int x : list) b.push_back(static_cast<std::uint8_t>(x));
  return b;
}

// One whole RTDE package from the stream (bounded wait).
rtde::Bytes read_package(TcpStream& s) {
  std::uint8_t header[3];
  if (s.read_exact(header, 3, milliseconds(2000)) != IoStatus::ok) return {};
  const std::size_t size = (std::size_t{header[0]} << 8) | header[1];
  rtde::Bytes p(header, header + 3);
  p.resize(size);
  if (size > 3 && s.read_exact(p.data() + 3, size - 3, milliseconds(2000)) != IoStatus::ok) {
    return {};
  }
  return p;
}

TEST(VirtualUr, AnswersTheRtdeHandshakeByteForByte) {
  VirtualUrController c(free_ports(), ur5_cell());
  c.start();
  TcpStream s = connect(c.ports().rtde);
  // Protocol 3 is refused, 2 accepted.
  const rtde::Bytes v3 = bytes({0, 5, 'V', 0, 3});
  ASSERT_EQ(s.write_all(v3.data(), v3.size(), milliseconds(1000)), IoStatus::ok);
  EXPECT_EQ(read_package(s), bytes({0, 4, 'V', 0}));
  const rtde::Bytes v2 = bytes({0, 5, 'V', 0, 2});
  s.write_all(v2.data(), v2.size(), milliseconds(1000));
  EXPECT_EQ(read_package(s), bytes({0, 4, 'V', 1}));
  // URControl 5.11.1.108318 (e-Series).
  const rtde::Bytes get_version = bytes({0, 3, 'v'});
  s.write_all(get_version.data(), 3, milliseconds(1000));
  EXPECT_EQ(read_package(s),
            bytes({0, 19, 'v', 0, 0, 0, 5, 0, 0, 0, 11, 0, 0, 0, 1, 0, 1, 0xA7, 0x1E}));
  // Outputs at 250 Hz: timestamp and a name the controller does not have.
  rtde::Bytes setup = bytes({0, 0, 'O', 0x40, 0x6F, 0x40, 0, 0, 0, 0, 0});
  for (const char ch : std::string("timestamp,no_such_field")) setup.push_back(ch);
  setup[1] = static_cast<std::uint8_t>(setup.size());
  s.write_all(setup.data(), setup.size(), milliseconds(1000));
  const rtde::Bytes reply = read_package(s);
  ASSERT_GT(reply.size(), 4u);
  EXPECT_EQ(reply[2], 'O');
  EXPECT_EQ(reply[3], 0);  // refused: recipe id 0
  EXPECT_EQ(std::string(reply.begin() + 4, reply.end()), "DOUBLE,NOT_FOUND");
  // The same without the unknown name: recipe 1; start; data packages with a timestamp that
  // starts above 40 s (URCL waits for that).
  rtde::Bytes good = bytes({0, 0, 'O', 0x40, 0x6F, 0x40, 0, 0, 0, 0, 0});
  for (const char ch : std::string("timestamp,robot_mode")) good.push_back(ch);
  good[1] = static_cast<std::uint8_t>(good.size());
  s.write_all(good.data(), good.size(), milliseconds(1000));
  const rtde::Bytes ok = read_package(s);
  EXPECT_EQ(std::string(ok.begin() + 3, ok.end()), std::string("\x01") + "DOUBLE,INT32");
  const rtde::Bytes start = bytes({0, 3, 'S'});
  s.write_all(start.data(), 3, milliseconds(1000));
  EXPECT_EQ(read_package(s), bytes({0, 4, 'S', 1}));
  const rtde::Bytes data = read_package(s);
  ASSERT_EQ(data.size(), 3u + 1u + 8u + 4u);
  EXPECT_EQ(data[2], 'U');
  EXPECT_EQ(data[3], 1);
  const rtde::Recipe recipe{
      1, {"timestamp", "robot_mode"}, {rtde::FieldType::DOUBLE, rtde::FieldType::INT32}};
  const auto values =
      rtde::parse_data(recipe, rtde::ByteSpan(data.data() + 3, data.size() - 3), true);
  EXPECT_GT(std::get<double>(values[0]), 40.0);
  EXPECT_EQ(std::get<std::int32_t>(values[1]), 7);  // RUNNING
  // Two packages 4 controller cycles (2 ms) apart: 250 Hz asked, 500 Hz controller.
  const rtde::Bytes next = read_package(s);
  const auto t2 = std::get<double>(
      rtde::parse_data(recipe, rtde::ByteSpan(next.data() + 3, next.size() - 3), true)[0]);
  EXPECT_NEAR(t2 - std::get<double>(values[0]), 0.004, 1e-9);
  c.stop();
}

TEST(VirtualUr, RefusesARateAboveItsMaximum) {
  VirtualUrController cb3(free_ports(false), ur5_cell());
  cb3.start();
  hal::ur::RtdeClient client;
  client.connect("127.0.0.1", cb3.ports().rtde, milliseconds(2000));
  EXPECT_EQ(client.controller_version().major, 3u);
  try {
    client.setup_outputs({"timestamp"}, 500.0);
    FAIL() << "a 500 Hz recipe on CB3 was accepted";
  } catch (const hal::ur::UrError& e) {
    EXPECT_NE(std::string(e.what()).find("500 Hz"), std::string::npos) << e.what();
  }
  EXPECT_EQ(client.setup_outputs({"timestamp"}, 125.0).id, 1);
}

TEST(VirtualUr, SecondClientClaimingAnOwnedInputGetsInUse) {
  VirtualUrController c(free_ports(), ur5_cell());
  c.start();
  hal::ur::RtdeClient first, second;
  first.connect("127.0.0.1", c.ports().rtde, milliseconds(2000));
  second.connect("127.0.0.1", c.ports().rtde, milliseconds(2000));
  EXPECT_EQ(first.setup_inputs({"input_int_register_24", "input_double_register_24"}).id, 1);
  try {
    second.setup_inputs({"input_int_register_30", "input_int_register_24"});
    FAIL() << "an owned input was granted twice";
  } catch (const hal::ur::UrError& e) {
    EXPECT_NE(std::string(e.what()).find("input_int_register_24 (in use by another RTDE client)"),
              std::string::npos)
        << e.what();
  }
  // A name no controller has: NOT_FOUND, named.
  try {
    second.setup_inputs({"input_int_register_99"});
    FAIL();
  } catch (const hal::ur::UrError& e) {
    EXPECT_NE(std::string(e.what()).find("input_int_register_99 (not known"), std::string::npos)
        << e.what();
  }
}

TEST(VirtualUr, DashboardWelcomesAndAnswersAsTheManualSays) {
  VirtualUrOptions o = free_ports();
  o.start_powered_off = true;
  VirtualUrController c(o, ur5_cell());
  c.start();
  TcpStream s = connect(c.ports().dashboard);
  net::LineReader lines(s);
  std::string line;
  ASSERT_EQ(lines.read_line(line, milliseconds(2000)), IoStatus::ok);
  EXPECT_EQ(line, "Connected: Universal Robots Dashboard Server");
  const auto ask = [&](const std::string& command) {
    s.write_all(command + "\n", milliseconds(1000));
    std::string reply;
    lines.read_line(reply, milliseconds(2000));
    return reply;
  };
  EXPECT_EQ(ask("robotmode"), "Robotmode: POWER_OFF");
  EXPECT_EQ(ask("power on"), "Powering on");
  EXPECT_EQ(ask("brake release"), "Brake releasing");
  std::string mode;
  for (int i = 0; i < 100 && mode != "Robotmode: RUNNING"; ++i) {
    std::this_thread::sleep_for(milliseconds(50));
    mode = ask("robotmode");
  }
  EXPECT_EQ(mode, "Robotmode: RUNNING");
  EXPECT_EQ(ask("safetystatus"), "Safetystatus: NORMAL");
  EXPECT_EQ(ask("no such command"), "could not understand: 'no such command'");
}

TEST(VirtualUr, PrimaryInterfaceSendsTheVersionMessageFirst) {
  VirtualUrController c(free_ports(false), ur5_cell());
  c.start();
  TcpStream s = connect(c.ports().primary);
  std::uint8_t size_bytes[4];
  ASSERT_EQ(s.read_exact(size_bytes, 4, milliseconds(2000)), IoStatus::ok);
  const std::size_t size = (std::size_t{size_bytes[0]} << 24) | (std::size_t{size_bytes[1]} << 16) |
                           (std::size_t{size_bytes[2]} << 8) | size_bytes[3];
  ASSERT_GT(size, 5u);
  ASSERT_LT(size, 200u);
  std::vector<std::uint8_t> package(size_bytes, size_bytes + 4);
  package.resize(size);
  ASSERT_EQ(s.read_exact(package.data() + 4, size - 4, milliseconds(2000)), IoStatus::ok);
  EXPECT_EQ(package[4], 20);  // robot message
  const auto decoded = protocols::primary::decode_package(package);
  ASSERT_TRUE(decoded) << decoded.error;
  const auto version = protocols::primary::decode_version_message(decoded.value->payload);
  ASSERT_TRUE(version) << version.error;
  EXPECT_EQ(version.value->project_name, "URControl");
  EXPECT_EQ(version.value->major, 3);  // CB3
}

TEST(VirtualUr, OtherScriptsAreAcknowledgedNotRun) {
  VirtualUrController c(free_ports(), ur5_cell());
  c.start();
  {
    TcpStream s = connect(c.ports().secondary);
    s.write_all("def prog():\n  movej([0,0,0,0,0,0])\nend\n", milliseconds(1000));
  }
  for (int i = 0; i < 100 && c.scripts_ignored() == 0; ++i) {
    std::this_thread::sleep_for(milliseconds(20));
  }
  EXPECT_EQ(c.scripts_ignored(), 1);
  EXPECT_EQ(c.scripts_run(), 0);
}

TEST(VirtualUr, TheSpeedSliderInputTakesEffectAndUnmodelledFieldsArePlausible) {
  VirtualUrController c(free_ports(), ur5_cell());
  c.start();
  hal::ur::RtdeClient client;
  client.connect("127.0.0.1", c.ports().rtde, milliseconds(2000));
  const rtde::Recipe out =
      client.setup_outputs({"speed_scaling", "target_speed_fraction", "tool_temperature",
                            "standard_analog_input0", "actual_main_voltage"},
                           125.0);
  const rtde::Recipe in = client.setup_inputs({"speed_slider_mask", "speed_slider_fraction"});
  client.start();
  client.send_inputs(in, {std::uint32_t{1}, 0.3});
  std::vector<rtde::Value> v;
  for (int i = 0; i < 200; ++i) {  // up to 1.6 s of packages
    const auto p = client.receive(milliseconds(500));
    if (!p || p->type != rtde::PackageType::data_package) continue;
    v = rtde::parse_data(out, p->payload, true);
    if (std::get<double>(v[1]) < 0.5) break;
  }
  ASSERT_EQ(v.size(), 5u);
  EXPECT_DOUBLE_EQ(std::get<double>(v[0]), 0.3);
  EXPECT_DOUBLE_EQ(std::get<double>(v[1]), 0.3);
  EXPECT_DOUBLE_EQ(std::get<double>(v[2]), 30.0);
  EXPECT_DOUBLE_EQ(std::get<double>(v[3]), 0.0);
  EXPECT_DOUBLE_EQ(std::get<double>(v[4]), 48.0);
}

}  // namespace
}  // namespace testbed::virtual_peer::ur
