#include "protocols/primary/version_message.h"

#include <algorithm>

#include "protocols/wire/byte_io.h"

namespace testbed::protocols::primary {

namespace {

// Bytes of the fixed fields before the project name (timestamp, source, type, name size) and
// after it (major, minor, bugfix, build): checked before they are read, so the reader (which
// throws past its end) never throws here.
constexpr std::size_t kHeaderBytes = 8 + 1 + 1 + 1;
constexpr std::size_t kVersionNumberBytes = 1 + 1 + 4 + 4;

}  // namespace

Generation generation_from_major_version(std::uint8_t major) {
  return major < 5 ? Generation::cb3 : Generation::e_series;
}

std::vector<std::uint8_t> encode_version_message(const VersionMessage& message) {
  const std::size_t name_size = std::min<std::size_t>(message.project_name.size(), 127);
  std::vector<std::uint8_t> payload;
  wire::ByteWriter writer(payload);
  writer.put(message.timestamp);
  writer.put(message.source);
  writer.put(kRobotMessageTypeVersion);
  writer.put(static_cast<std::int8_t>(name_size));
  writer.put_bytes(std::string_view(message.project_name).substr(0, name_size));
  writer.put(message.major);
  writer.put(message.minor);
  writer.put(message.bugfix);
  writer.put(message.build);
  writer.put_bytes(message.build_date);
  return encode_package(PackageType::robot_message, payload);
}

Decoded<VersionMessage> decode_version_message(std::span<const std::uint8_t> payload) {
  using Result = Decoded<VersionMessage>;
  if (payload.size() < kHeaderBytes) {
    return Result::fail("version message: robot message header truncated");
  }
  wire::ByteReader reader(payload);
  VersionMessage message;
  message.timestamp = reader.get<std::uint64_t>();
  message.source = reader.get<std::int8_t>();
  const auto message_type = reader.get<std::int8_t>();
  const auto name_size = reader.get<std::int8_t>();
  if (message_type != kRobotMessageTypeVersion) {
    return Result::fail("robot message type " + std::to_string(message_type) +
                        " is not a version message (3)");
  }
  if (name_size < 0 || static_cast<std::size_t>(name_size) > reader.remaining()) {
    return Result::fail("version message: project name size " + std::to_string(name_size) +
                        " does not fit the " + std::to_string(reader.remaining()) + " bytes left");
  }
  message.project_name = reader.get_string(static_cast<std::size_t>(name_size));
  if (reader.remaining() < kVersionNumberBytes) {
    return Result::fail("version message: version numbers truncated");
  }
  message.major = reader.get<std::uint8_t>();
  message.minor = reader.get<std::uint8_t>();
  message.bugfix = reader.get<std::int32_t>();
  message.build = reader.get<std::int32_t>();
  message.build_date = reader.rest();
  return Result::ok(std::move(message));
}

}  // namespace testbed::protocols::primary
