// RTDE packages against byte sequences written out by hand from UR's RTDE guide (uint16 size,
// uint8 type, big-endian payload), for protocol versions 1 and 2, and the malformed packages a
// parser must refuse cleanly.
#include <gtest/gtest.h>

#include "protocols/rtde/rtde_codec.h"

namespace testbed::protocols::rtde {
namespace {

Bytes bytes(std::initializer_list<int> list) {
  Bytes b;
  for (const int x : list) b.push_back(static_cast<std::uint8_t>(x));
  return b;
}

ByteSpan payload_of(const Bytes& package) {
  return ByteSpan(package.data() + kHeaderSize, package.size() - kHeaderSize);
}

TEST(RtdeCodec, ProtocolVersionRequestIsSizeTypeAndVersion) {
  // size 5 = 3 header + uint16 version 2, type 'V' (86)
  EXPECT_EQ(encode(ProtocolVersionRequest{2}), bytes({0x00, 0x05, 86, 0x00, 0x02}));
  const Package p = decode_package(bytes({0x00, 0x05, 86, 0x00, 0x01}));
  EXPECT_EQ(p.type, PackageType::request_protocol_version);
  EXPECT_EQ(parse_protocol_version_request(p.payload).version, 1);
  EXPECT_EQ(encode_accepted(PackageType::request_protocol_version, true),
            bytes({0x00, 0x04, 86, 0x01}));
}

TEST(RtdeCodec, ControllerVersionIsFourBigEndianWords) {
  const Bytes reply = bytes({0x00, 19, 'v', 0, 0, 0, 5, 0, 0, 0, 11, 0, 0, 0, 1, 0, 1, 0xA8, 0x9C});
  const ControllerVersion v = parse_controller_version(decode_package(reply).payload);
  EXPECT_EQ(v.major, 5u);
  EXPECT_EQ(v.minor, 11u);
  EXPECT_EQ(v.bugfix, 1u);
  EXPECT_EQ(v.build, 108700u);
  EXPECT_EQ(encode(v), reply);
}

TEST(RtdeCodec, SetupOutputsCarriesTheFrequencyOnlyInVersion2) {
  const SetupOutputsRequest request{125.0, {"timestamp", "actual_q"}};
  // 125.0 as an IEEE double, big-endian: 40 5F 40 00 00 00 00 00
  Bytes v2 = bytes({0x00, 3 + 8 + 18, 'O', 0x40, 0x5F, 0x40, 0, 0, 0, 0, 0});
  for (const char c : std::string("timestamp,actual_q")) v2.push_back(static_cast<std::uint8_t>(c));
  EXPECT_EQ(encode(request, 2), v2);
  const SetupOutputsRequest back = parse_setup_outputs_request(payload_of(v2), 2);
  EXPECT_DOUBLE_EQ(back.frequency_hz, 125.0);
  EXPECT_EQ(back.names, request.names);

  Bytes v1 = bytes({0x00, 3 + 18, 'O'});
  for (const char c : std::string("timestamp,actual_q")) v1.push_back(static_cast<std::uint8_t>(c));
  EXPECT_EQ(encode(request, 1), v1);
  EXPECT_EQ(parse_setup_outputs_request(payload_of(v1), 1).names, request.names);
}

TEST(RtdeCodec, ATrailingCommaIsAcceptedAndEmptyNamesAreNot) {
  EXPECT_EQ(split_names("a,b,"), (std::vector<std::string>{"a", "b"}));
  EXPECT_THROW(split_names("a,,b"), WireError);
  EXPECT_THROW(split_names("a, b"), WireError);
}

TEST(RtdeCodec, SetupReplyNamesEachTypeAndMarksUnknownOnes) {
  Bytes reply = bytes({0x00, 0, 'O', 1});
  for (const char c : std::string("DOUBLE,VECTOR6D,NOT_FOUND")) {
    reply.push_back(static_cast<std::uint8_t>(c));
  }
  reply[1] = static_cast<std::uint8_t>(reply.size());
  const SetupReply r = parse_setup_reply(decode_package(reply).payload, 2);
  EXPECT_EQ(r.recipe_id, 1);
  EXPECT_EQ(r.types, (std::vector<std::string>{"DOUBLE", "VECTOR6D", "NOT_FOUND"}));
  EXPECT_FALSE(r.field_types().has_value());  // NOT_FOUND is not a type
  EXPECT_EQ(encode(r, PackageType::setup_outputs, 2), reply);
}

TEST(RtdeCodec, DataPackageHasTheRecipeIdThenTheFieldsInOrder) {
  const Recipe recipe{2,
                      {"output_int_register_24", "timestamp", "runtime_state"},
                      {FieldType::INT32, FieldType::DOUBLE, FieldType::UINT32}};
  // id 2; int32 -3; double 42.5 (40 45 40 00 ...); uint32 2
  const Bytes wire = bytes({0x00, 3 + 1 + 4 + 8 + 4,
                            'U',  2,
                            0xFF, 0xFF,
                            0xFF, 0xFD,
                            0x40, 0x45,
                            0x40, 0,
                            0,    0,
                            0,    0,
                            0,    0,
                            0,    2});
  const std::vector<Value> values = parse_data(recipe, decode_package(wire).payload, true);
  EXPECT_EQ(std::get<std::int32_t>(values[0]), -3);
  EXPECT_DOUBLE_EQ(std::get<double>(values[1]), 42.5);
  EXPECT_EQ(std::get<std::uint32_t>(values[2]), 2u);
  EXPECT_EQ(encode_data(recipe, values, true), wire);
  // Version 1 output packages carry no recipe id.
  const Bytes v1(wire.begin() + 4, wire.end());
  Bytes v1_package = bytes({0x00, static_cast<int>(3 + v1.size()), 'U'});
  v1_package.insert(v1_package.end(), v1.begin(), v1.end());
  EXPECT_EQ(std::get<std::int32_t>(parse_data(recipe, payload_of(v1_package), false)[0]), -3);
}

TEST(RtdeCodec, TextMessageHasLengthPrefixedMessageAndSource) {
  const Bytes wire = bytes({0x00, 3 + 1 + 2 + 1 + 3 + 1, 'M', 2, 'h', 'i', 3, 'P', 'C', '1', 1});
  const TextMessage m = parse_text_message(decode_package(wire).payload);
  EXPECT_EQ(m.message, "hi");
  EXPECT_EQ(m.source, "PC1");
  EXPECT_EQ(m.level, TextMessage::error);
  EXPECT_EQ(encode(m), wire);
}

TEST(RtdeCodec, MalformedPackagesGiveCleanErrors) {
  // A size smaller than the header, a size larger than what came, an unknown type.
  EXPECT_THROW(package_size(bytes({0x00, 0x02, 'V'})), WireError);
  EXPECT_THROW(decode_package(bytes({0x00, 0x09, 'V', 0x00, 0x02})), WireError);
  EXPECT_THROW(decode_package(bytes({0x00, 0x04, 'Z', 0x00})), WireError);
  // A short version reply, a controller version with a byte too many.
  EXPECT_THROW(parse_accepted(ByteSpan()), WireError);
  EXPECT_THROW(parse_controller_version(Bytes(17, 0)), WireError);
  // A text message whose length byte runs past the end.
  EXPECT_THROW(parse_text_message(bytes({200, 'a'})), WireError);
  // A data package for another recipe, and one with a field missing.
  const Recipe recipe{1, {"timestamp"}, {FieldType::DOUBLE}};
  EXPECT_THROW(parse_data(recipe, bytes({2, 0, 0, 0, 0, 0, 0, 0, 0}), true), WireError);
  EXPECT_THROW(parse_data(recipe, bytes({1, 0, 0, 0}), true), WireError);
  EXPECT_THROW(data_recipe_id(ByteSpan()), WireError);
  // A name list over RTDE's 2048-byte limit.
  EXPECT_THROW(parse_setup_inputs_request(Bytes(3000, 'a')), WireError);
}

TEST(RtdeFields, TheGuidesFieldsHaveTheirPublishedTypes) {
  EXPECT_EQ(output_field_type("timestamp"), FieldType::DOUBLE);
  EXPECT_EQ(output_field_type("actual_q"), FieldType::VECTOR6D);
  EXPECT_EQ(output_field_type("robot_mode"), FieldType::INT32);
  EXPECT_EQ(output_field_type("runtime_state"), FieldType::UINT32);
  EXPECT_EQ(output_field_type("actual_digital_input_bits"), FieldType::UINT64);
  EXPECT_EQ(output_field_type("joint_mode"), FieldType::VECTOR6INT32);
  EXPECT_EQ(output_field_type("tcp_offset"), FieldType::VECTOR6D);
  EXPECT_EQ(output_field_type("output_double_register_47"), FieldType::DOUBLE);
  EXPECT_EQ(output_field_type("output_bit_register_127"), FieldType::BOOL);
  EXPECT_FALSE(output_field_type("output_int_register_48").has_value());
  EXPECT_EQ(input_field_type("speed_slider_fraction"), FieldType::DOUBLE);
  EXPECT_EQ(input_field_type("standard_digital_output"), FieldType::UINT8);
  EXPECT_EQ(input_field_type("external_force_torque"), FieldType::VECTOR6D);
  EXPECT_FALSE(input_field_type("actual_q").has_value());
  for (const auto& [name, type] : output_fields()) EXPECT_GT(type_size(type), 0u) << name;
}

}  // namespace
}  // namespace testbed::protocols::rtde
