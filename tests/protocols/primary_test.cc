// The primary interface codec against packages assembled byte by byte from UR's "Client
// Interface" document (not by the encoder), and against malformed input.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "protocols/primary/package.h"
#include "protocols/primary/robot_state.h"
#include "protocols/primary/urscript.h"
#include "protocols/primary/version_message.h"

namespace testbed::protocols::primary {
namespace {

using Bytes = std::vector<std::uint8_t>;

void append(Bytes& bytes, std::initializer_list<std::uint8_t> more) {
  bytes.insert(bytes.end(), more.begin(), more.end());
}

void append_text(Bytes& bytes, std::string_view text) {
  bytes.insert(bytes.end(), text.begin(), text.end());
}

// Version message of an e-Series 5.11.1.108318 controller, field by field.
Bytes hand_made_version_message() {
  Bytes bytes;
  append(bytes, {0x00, 0x00, 0x00, 0x37});        // messageSize 55
  append(bytes, {0x14});                          // messageType 20: robot message
  append(bytes, {0, 0, 0, 0, 0, 0, 0x30, 0x39});  // timestamp 12345
  append(bytes, {0xFE});                          // source -2
  append(bytes, {0x03});                          // robot message type 3: version
  append(bytes, {0x09});                          // project name size
  append_text(bytes, "URControl");
  append(bytes, {0x05, 0x0B});              // major 5, minor 11
  append(bytes, {0x00, 0x00, 0x00, 0x01});  // bugfix 1
  append(bytes, {0x00, 0x01, 0xA7, 0x1E});  // build 108318
  append_text(bytes, "19-11-2021, 14:39:11");
  return bytes;
}

// Robot mode data, CB3 3.5+ / e-Series layout (47 bytes): running, speed scaling 0.5.
Bytes hand_made_robot_mode_data() {
  Bytes bytes;
  append(bytes, {0x00, 0x00, 0x00, 0x2F, 0x00});        // packageSize 47, type 0
  append(bytes, {0, 0, 0, 0, 0x02, 0x62, 0x5A, 0x00});  // timestamp 40000000 us
  append(bytes, {1, 1, 1, 0, 0, 1, 0});                 // connected, enabled, power on, running
  append(bytes, {0x07, 0x00});                          // robotMode RUNNING, controlMode position
  append(bytes, {0x3F, 0xF0, 0, 0, 0, 0, 0, 0});        // targetSpeedFraction 1.0
  append(bytes, {0x3F, 0xE0, 0, 0, 0, 0, 0, 0});        // speedScaling 0.5
  append(bytes, {0x3F, 0xF0, 0, 0, 0, 0, 0, 0});        // targetSpeedFractionLimit 1.0
  append(bytes, {0x00});                                // reserved
  return bytes;
}

TEST(PrimaryPackage, DecodesTheHeader) {
  const Bytes bytes = hand_made_version_message();
  const auto package = decode_package(bytes);
  ASSERT_TRUE(package) << package.error;
  EXPECT_EQ(package.value->type, static_cast<std::uint8_t>(PackageType::robot_message));
  EXPECT_EQ(package.value->size, 55u);
  EXPECT_EQ(package.value->payload.size(), 50u);
}

TEST(PrimaryPackage, RejectsBadSizesCleanly) {
  EXPECT_FALSE(decode_package(Bytes{}));
  EXPECT_FALSE(decode_package(Bytes{0x00, 0x00, 0x00, 0x05}));  // header cut short
  const auto negative = decode_package(Bytes{0xFF, 0xFF, 0xFF, 0xFF, 0x10});
  EXPECT_FALSE(negative);
  EXPECT_NE(negative.error.find("-1"), std::string::npos) << negative.error;
  EXPECT_FALSE(decode_package(Bytes{0x00, 0x00, 0x00, 0x04, 0x10}));  // below the header
  const auto too_large = decode_package(Bytes{0x00, 0x00, 0x00, 0x09, 0x10, 0x01});
  EXPECT_FALSE(too_large);
  EXPECT_NE(too_large.error.find("larger"), std::string::npos) << too_large.error;
  const auto empty = decode_package(Bytes{0x00, 0x00, 0x00, 0x05, 0x10, 0xAA});
  ASSERT_TRUE(empty);  // a 5-byte package; the 0xAA is the next one's first byte
  EXPECT_TRUE(empty.value->payload.empty());
}

TEST(PrimaryVersionMessage, DecodesTheHandMadeBytes) {
  const Bytes bytes = hand_made_version_message();
  const auto package = decode_package(bytes);
  ASSERT_TRUE(package);
  const auto version = decode_version_message(package.value->payload);
  ASSERT_TRUE(version) << version.error;
  EXPECT_EQ(version.value->timestamp, 12345u);
  EXPECT_EQ(version.value->source, -2);
  EXPECT_EQ(version.value->project_name, "URControl");
  EXPECT_EQ(version.value->major, 5);
  EXPECT_EQ(version.value->minor, 11);
  EXPECT_EQ(version.value->bugfix, 1);
  EXPECT_EQ(version.value->build, 108318);
  EXPECT_EQ(version.value->build_date, "19-11-2021, 14:39:11");
}

TEST(PrimaryVersionMessage, EncodesTheSameBytes) {
  VersionMessage message;
  message.timestamp = 12345;
  message.major = 5;
  message.minor = 11;
  message.bugfix = 1;
  message.build = 108318;
  message.build_date = "19-11-2021, 14:39:11";
  EXPECT_EQ(encode_version_message(message), hand_made_version_message());
}

TEST(PrimaryVersionMessage, RejectsMalformedPayloads) {
  const Bytes bytes = hand_made_version_message();
  const std::span<const std::uint8_t> payload(bytes.data() + 5, bytes.size() - 5);
  EXPECT_FALSE(decode_version_message(payload.first(9)));  // robot message header cut short
  Bytes text_message(payload.begin(), payload.end());
  text_message[9] = 6;  // robot message type 6: text, not version
  EXPECT_FALSE(decode_version_message(text_message));
  Bytes negative_name(payload.begin(), payload.end());
  negative_name[10] = 0x80;  // project name size -128
  EXPECT_FALSE(decode_version_message(negative_name));
  Bytes long_name(payload.begin(), payload.end());
  long_name[10] = 0x7F;  // 127 bytes of name: past the end
  EXPECT_FALSE(decode_version_message(long_name));
  EXPECT_FALSE(decode_version_message(payload.first(25)));  // build number cut short
  const auto no_date = decode_version_message(payload.first(30));
  ASSERT_TRUE(no_date) << no_date.error;  // the date is "the rest": it may be empty
  EXPECT_EQ(no_date.value->build_date, "");
}

TEST(PrimaryRobotState, DecodesHandMadeRobotModeDataAndSkipsUnknownSubPackages) {
  Bytes payload = hand_made_robot_mode_data();
  append(payload, {0x00, 0x00, 0x00, 0x08, 0x03, 0xAA, 0xBB, 0xCC});  // masterboard: skipped
  append(payload, {0x00, 0x00, 0x00, 0x05, 0x63});                    // unknown type 99, empty
  const auto state = decode_robot_state(payload);
  ASSERT_TRUE(state) << state.error;
  ASSERT_TRUE(state.value->robot_mode);
  const RobotModeData& mode = *state.value->robot_mode;
  EXPECT_EQ(mode.timestamp, 40000000u);
  EXPECT_TRUE(mode.is_real_robot_connected);
  EXPECT_TRUE(mode.is_robot_power_on);
  EXPECT_FALSE(mode.is_emergency_stopped);
  EXPECT_TRUE(mode.is_program_running);
  EXPECT_FALSE(mode.is_program_paused);
  EXPECT_EQ(mode.robot_mode, 7);
  EXPECT_DOUBLE_EQ(mode.speed_scaling, 0.5);
  EXPECT_DOUBLE_EQ(mode.target_speed_fraction_limit, 1.0);
  EXPECT_FALSE(state.value->joint_data);
  EXPECT_EQ(state.value->skipped_sub_types, (std::vector<std::uint8_t>{3, 99}));
}

TEST(PrimaryRobotState, RobotModeDataEncodesTheHandMadeBytes) {
  RobotState state;
  state.robot_mode = RobotModeData{};
  RobotModeData& mode = *state.robot_mode;
  mode.timestamp = 40000000;
  mode.is_robot_power_on = true;
  mode.is_program_running = true;
  mode.robot_mode = 7;
  mode.speed_scaling = 0.5;
  const Bytes bytes = encode_robot_state(state);
  ASSERT_EQ(bytes.size(), 5u + 47u);
  EXPECT_EQ(Bytes(bytes.begin() + 5, bytes.end()), hand_made_robot_mode_data());
  // CB3 3.2-3.4 sent 46 bytes (no reserved byte): not the 3.5+ layout.
  Bytes old_cb3 = hand_made_robot_mode_data();
  old_cb3.pop_back();
  old_cb3[3] = 0x2E;
  const auto rejected = decode_robot_state(old_cb3);
  EXPECT_FALSE(rejected);
  EXPECT_NE(rejected.error.find("robot mode data"), std::string::npos) << rejected.error;
}

TEST(PrimaryRobotState, JointAndCartesianLayoutsMatchTheDocument) {
  RobotState state;
  state.joint_data = JointData{};
  state.joint_data->joints[0].q_actual = 1.5;
  state.joint_data->joints[5].joint_mode = 253;
  state.joint_data->joints[5].current_actual = 2.0f;  // float 2.0 = 0x40000000
  state.cartesian_info = CartesianInfo{};
  state.cartesian_info->flange_pose[2] = 0.25;
  const Bytes bytes = encode_robot_state(state);
  ASSERT_EQ(bytes.size(), 5u + 251u + 101u);
  EXPECT_EQ(bytes[4], 16);  // robot state
  // Joint data: size 251 = 0xFB, type 1, then joint 0's q_actual = 1.5 = 0x3FF8000000000000.
  EXPECT_EQ(Bytes(bytes.begin() + 5, bytes.begin() + 18),
            (Bytes{0, 0, 0, 0xFB, 0x01, 0x3F, 0xF8, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(bytes[5 + 250], 253);  // the last joint's jointMode ends the sub-package
  // Joint 5 starts at 5 + 5 + 5 * 41 = 215; I_actual follows its three doubles.
  EXPECT_EQ(Bytes(bytes.begin() + 215 + 24, bytes.begin() + 215 + 28), (Bytes{0x40, 0, 0, 0}));
  // Cartesian info: size 101 = 0x65, type 4, X, Y, then Z = 0.25 = 0x3FD0000000000000.
  const std::size_t cartesian = 5 + 251;
  EXPECT_EQ(Bytes(bytes.begin() + cartesian, bytes.begin() + cartesian + 5),
            (Bytes{0, 0, 0, 0x65, 0x04}));
  EXPECT_EQ(bytes[cartesian + 5 + 16], 0x3F);
  EXPECT_EQ(bytes[cartesian + 5 + 17], 0xD0);

  const auto package = decode_package(bytes);
  ASSERT_TRUE(package);
  const auto decoded = decode_robot_state(package.value->payload);
  ASSERT_TRUE(decoded) << decoded.error;
  ASSERT_TRUE(decoded.value->joint_data && decoded.value->cartesian_info);
  EXPECT_DOUBLE_EQ(decoded.value->joint_data->joints[0].q_actual, 1.5);
  EXPECT_DOUBLE_EQ(decoded.value->cartesian_info->flange_pose[2], 0.25);
}

TEST(PrimaryRobotState, RejectsSubPackagesThatLie) {
  const Bytes mode = hand_made_robot_mode_data();
  // Truncated: the size says 47, 20 bytes are there.
  const auto truncated = decode_robot_state(std::span(mode).first(20));
  EXPECT_FALSE(truncated);
  EXPECT_NE(truncated.error.find("sub-package"), std::string::npos) << truncated.error;
  // A sub-package header cut short after a good sub-package.
  Bytes short_header = mode;
  append(short_header, {0x00, 0x00, 0x01});
  EXPECT_FALSE(decode_robot_state(short_header));
  // Size below its own header, and negative.
  EXPECT_FALSE(decode_robot_state(Bytes{0, 0, 0, 0x02, 0x03}));
  EXPECT_FALSE(decode_robot_state(Bytes{0x80, 0, 0, 0, 0x03}));
  // Robot mode data whose size is honest but too small for the layout.
  Bytes small_mode{0x00, 0x00, 0x00, 0x0A, 0x00, 1, 2, 3, 4, 5};
  EXPECT_FALSE(decode_robot_state(small_mode));
  Bytes small_joints{0x00, 0x00, 0x00, 0x06, 0x01, 0x00};
  EXPECT_FALSE(decode_robot_state(small_joints));
  // No sub-packages at all is a valid, empty state.
  const auto empty = decode_robot_state(Bytes{});
  ASSERT_TRUE(empty);
  EXPECT_FALSE(empty.value->robot_mode);
}

TEST(PrimaryVersionMessage, GenerationComesFromTheMajorVersion) {
  EXPECT_EQ(generation_from_major_version(3), Generation::cb3);
  EXPECT_EQ(generation_from_major_version(5), Generation::e_series);
}

TEST(PrimaryUrscript, AcceptsTextEndingWithNewline) {
  EXPECT_TRUE(looks_like_urscript("def prog():\n  movej([0,0,0,0,0,0])\nend\n"));
  EXPECT_TRUE(looks_like_urscript("textmsg(\"hi\")\r\n"));
  EXPECT_FALSE(looks_like_urscript(""));
  EXPECT_FALSE(looks_like_urscript("movej([0,0,0,0,0,0])"));  // not finished yet
  EXPECT_FALSE(looks_like_urscript(std::string_view("\x00\x00\x00\x05\x10\n", 6)));
}

}  // namespace
}  // namespace testbed::protocols::primary
