// EGM datagrams against protocol-buffers bytes written out by hand from egm.proto's field
// numbers and types (tag = field << 3 | wire type; varints; little-endian fixed64 doubles;
// proto2 repeated doubles unpacked, one tag each), so the project's .proto is checked against
// the wire format, not against itself. And the datagrams the codec must refuse.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "protocols/egm/egm_codec.h"

namespace testbed::protocols::egm {
namespace {

Bytes bytes(std::initializer_list<int> list) {
  Bytes b;
  for (const int x : list) b.push_back(static_cast<std::uint8_t>(x));
  return b;
}

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// degrees -> radians as the codec's inverse (the wire is in degrees).
double rad(double deg) { return deg / (180.0 / std::numbers::pi); }

// An EgmJoints body, 6 doubles each tagged 0x09 (field 1, fixed64): 0, 90, -45, 180, 10, 22.5 deg.
const Bytes kJoints6 = bytes({
    0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // 0
    0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x56, 0x40,  // 90
    0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x46, 0xC0,  // -45
    0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x66, 0x40,  // 180
    0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x24, 0x40,  // 10
    0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x36, 0x40,  // 22.5
});
const Joints kJointsRad{rad(0), rad(90), rad(-45), rad(180), rad(10), rad(22.5)};

// EgmRobot as an IRC5 sends it in joint mode with force control on.
Bytes robot_bytes() {
  return cat({
      // header (1, LEN 7): seqno (1) = 7, tm (2) = 1234 = varint D2 09, mtype (3) = DATA (2)
      bytes({0x0A, 0x07, 0x08, 0x07, 0x10, 0xD2, 0x09, 0x18, 0x02}),
      // feedBack (2, LEN 56) { joints (1, LEN 54) {...} }
      bytes({0x12, 0x38, 0x0A, 0x36}),
      kJoints6,
      // planned (3, LEN 56) { joints (1, LEN 54) {...} }
      bytes({0x1A, 0x38, 0x0A, 0x36}),
      kJoints6,
      // motorState (4) { state = MOTORS_ON }, mciState (5) { state = MCI_RUNNING }
      bytes({0x22, 0x02, 0x08, 0x01, 0x2A, 0x02, 0x08, 0x03}),
      // mciConvergenceMet (6, varint) = true; rapidExecState (8) { state = RAPID_RUNNING }
      bytes({0x30, 0x01, 0x42, 0x02, 0x08, 0x02}),
      // measuredForce (9, LEN 56) { fcActive (1) = true, force (2, fixed64) x 6 }
      bytes({0x4A, 0x38, 0x08, 0x01}),
      bytes({0x11, 0, 0, 0, 0, 0, 0, 0, 0}),        // Fx 0
      bytes({0x11, 0, 0, 0, 0, 0, 0, 0xE0, 0x3F}),  // Fy 0.5
      bytes({0x11, 0, 0, 0, 0, 0, 0, 0x14, 0x40}),  // Fz 5
      bytes({0x11, 0, 0, 0, 0, 0, 0, 0, 0}),        // Tx 0
      bytes({0x11, 0, 0, 0, 0, 0, 0, 0, 0}),        // Ty 0
      bytes({0x11, 0, 0, 0, 0, 0, 0, 0xD0, 0x3F}),  // Tz 0.25
      // utilizationRate (10, fixed64) = 12.5
      bytes({0x51, 0, 0, 0, 0, 0, 0, 0x29, 0x40}),
  });
}

TEST(EgmCodec, DecodesAHandMadeEgmRobot) {
  const RobotMessage m = decode_robot(robot_bytes());
  EXPECT_EQ(m.seqno, 7u);
  EXPECT_EQ(m.tm_ms, 1234u);
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(m.q_rad[i], kJointsRad[i]) << i;
  ASSERT_TRUE(m.planned_q_rad);
  EXPECT_DOUBLE_EQ((*m.planned_q_rad)[1], std::numbers::pi / 2);
  EXPECT_EQ(m.motor_state, MotorState::on);
  EXPECT_EQ(m.mci_state, MciState::running);
  EXPECT_EQ(m.rapid_state, RapidState::running);
  EXPECT_TRUE(m.convergence_met);
  EXPECT_TRUE(m.force_active);
  ASSERT_TRUE(m.force);
  EXPECT_EQ(*m.force, (std::array<double, 6>{0.0, 0.5, 5.0, 0.0, 0.0, 0.25}));
  ASSERT_TRUE(m.utilization_percent);
  EXPECT_EQ(*m.utilization_percent, 12.5);
  EXPECT_FALSE(m.tcp_position_m);
  // And the codec writes the same message back to the same bytes (fields in number order).
  EXPECT_EQ(encode(m), robot_bytes());
}

TEST(EgmCodec, EncodesAnEgmSensorByteForByte) {
  SensorMessage s;
  s.seqno = 3;
  s.tm_ms = 40;
  s.q_rad = kJointsRad;
  s.qd_rad_s = Joints{rad(0.5), rad(0), rad(-90), rad(45), rad(0), rad(0)};
  const Bytes expected = cat({
      // header (1, LEN 6): seqno 3, tm 40, mtype CORRECTION (3)
      bytes({0x0A, 0x06, 0x08, 0x03, 0x10, 0x28, 0x18, 0x03}),
      // planned (2, LEN 56) { joints (1, LEN 54) }
      bytes({0x12, 0x38, 0x0A, 0x36}),
      kJoints6,
      // speedRef (3, LEN 56) { joints (1, LEN 54) }: 0.5, 0, -90, 45, 0, 0 deg/s
      bytes({0x1A, 0x38, 0x0A, 0x36}),
      bytes({0x09, 0, 0, 0, 0, 0, 0, 0xE0, 0x3F}),
      bytes({0x09, 0, 0, 0, 0, 0, 0, 0, 0}),
      bytes({0x09, 0, 0, 0, 0, 0, 0x80, 0x56, 0xC0}),
      bytes({0x09, 0, 0, 0, 0, 0, 0x80, 0x46, 0x40}),
      bytes({0x09, 0, 0, 0, 0, 0, 0, 0, 0}),
      bytes({0x09, 0, 0, 0, 0, 0, 0, 0, 0}),
  });
  EXPECT_EQ(encode(s), expected);
  const SensorMessage back = decode_sensor(expected);
  EXPECT_EQ(back.seqno, 3u);
  ASSERT_TRUE(back.qd_rad_s);
  EXPECT_DOUBLE_EQ((*back.qd_rad_s)[2], -std::numbers::pi / 2);
}

TEST(EgmCodec, APackedJointListDecodesToo) {
  // proto3-style packed repeated doubles (joints (1, LEN 48) of raw fixed64): protobuf parsers
  // accept both forms, and so must we.
  Bytes packed = bytes({0x0A, 0x30});
  for (std::size_t i = 0; i < kJoints6.size(); i += 9) {
    packed.insert(packed.end(), kJoints6.begin() + static_cast<long>(i) + 1,
                  kJoints6.begin() + static_cast<long>(i) + 9);
  }
  const Bytes datagram = cat({bytes({0x0A, 0x02, 0x18, 0x02, 0x12, 0x34, 0x0A, 0x32}), packed});
  const RobotMessage m = decode_robot(datagram);
  EXPECT_DOUBLE_EQ(m.q_rad[3], std::numbers::pi);
  EXPECT_EQ(m.motor_state, MotorState::undefined);
  EXPECT_FALSE(m.force_active);
}

TEST(EgmCodec, RefusesWhatIsNotAnEgmRobot) {
  const auto refused = [](const Bytes& b, const std::string& words) {
    try {
      decode_robot(b);
      ADD_FAILURE() << "accepted; expected: " << words;
    } catch (const EgmError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused({}, "empty");
  refused(Bytes(1401, 0x00), "more than the 1400");
  refused(bytes({'h', 'e', 'l', 'l', 'o', 0xFF}), "not a protocol buffers");
  // A header of another type (an EgmSensor sent back): mtype CORRECTION.
  refused(cat({bytes({0x0A, 0x02, 0x18, 0x03, 0x12, 0x38, 0x0A, 0x36}), kJoints6}),
          "message type 3");
  refused(bytes({0x0A, 0x02, 0x18, 0x02}), "no feedBack joints");
  refused(cat({bytes({0x12, 0x38, 0x0A, 0x36}), kJoints6}), "no header");
  // Five joints.
  refused(cat({bytes({0x0A, 0x02, 0x18, 0x02, 0x12, 0x2F, 0x0A, 0x2D}),
               Bytes(kJoints6.begin(), kJoints6.begin() + 45)}),
          "5 joints");
  // A NaN joint (fixed64 0x7FF8000000000000).
  Bytes nan_joint = kJoints6;
  nan_joint[7] = 0xF8;
  nan_joint[8] = 0x7F;
  refused(cat({bytes({0x0A, 0x02, 0x18, 0x02, 0x12, 0x38, 0x0A, 0x36}), nan_joint}),
          "not a finite number");
  // A length that runs past the datagram.
  refused(bytes({0x0A, 0x7F, 0x08, 0x01}), "not a protocol buffers");
  // A required field missing: motorState {} without its state.
  refused(
      cat({bytes({0x0A, 0x02, 0x18, 0x02, 0x12, 0x38, 0x0A, 0x36}), kJoints6, bytes({0x22, 0x00})}),
      "a required field is missing");
}

TEST(EgmCodec, RefusesSensorMessagesWithoutJointTargets) {
  EXPECT_THROW(decode_sensor(bytes({0x0A, 0x02, 0x18, 0x03})), EgmError);
  SensorMessage s;
  s.q_rad[2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(encode(s), EgmError);
}

// The fuzzer's seed corpus and any crash it found (fuzz/regressions/egm-*): decoded or refused
// with an EgmError, nothing else; the seeds are real messages and decode.
TEST(EgmCodec, TheFuzzCorpusDecodesOrIsRefusedCleanly) {
  namespace fs = std::filesystem;
  const fs::path root(TESTBED_SOURCE_DIR "/fuzz");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(root / "corpus" / "egm")) files.push_back(e.path());
  if (fs::exists(root / "regressions")) {
    for (const auto& e : fs::directory_iterator(root / "regressions")) {
      if (e.path().filename().string().starts_with("egm-")) files.push_back(e.path());
    }
  }
  ASSERT_GE(files.size(), 3u);
  int decoded = 0;
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    const Bytes b(text.begin(), text.end());
    try {
      decode_robot(b);
      ++decoded;
    } catch (const EgmError&) {
    }
    try {
      decode_sensor(b);
      ++decoded;
    } catch (const EgmError&) {
    }
  }
  EXPECT_GE(decoded, 3);
}

}  // namespace
}  // namespace testbed::protocols::egm
