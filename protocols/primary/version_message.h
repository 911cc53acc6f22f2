#pragma once
// The version message: a robot message (package type 20) the controller sends first on every
// new primary/secondary connection. Source: UR "Client Interface" document, "Version Message"
// (CB3 3.x and e-Series 5.x: the same layout). After the 5-byte package header:
//   uint64 timestamp, int8 source (-2), int8 robotMessageType (3 = version),
//   int8 projectNameSize, char projectName[projectNameSize] ("URControl"),
//   uint8 majorVersion, uint8 minorVersion, int32 bugfixVersion, int32 buildNumber,
//   char buildDate[] (the rest of the package).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "protocols/primary/package.h"

namespace testbed::protocols::primary {

inline constexpr std::int8_t kRobotMessageSourceController = -2;
inline constexpr std::int8_t kRobotMessageTypeVersion = 3;

struct VersionMessage {
  std::uint64_t timestamp = 0;
  std::int8_t source = kRobotMessageSourceController;
  std::string project_name = "URControl";
  std::uint8_t major = 5;  // < 5 CB3, 5 e-Series, >= 10 PolyScope X (how clients tell them apart)
  std::uint8_t minor = 11;
  std::int32_t bugfix = 1;
  std::int32_t build = 108318;
  std::string build_date = "19-11-2021, 14:39:11";
};

// The robot generation a client infers from majorVersion: < 5 CB3, 5 e-Series (>= 10 is
// PolyScope X: its primary layouts are not described here, it counts as e-Series).
enum class Generation { cb3, e_series };
Generation generation_from_major_version(std::uint8_t major);

// The whole package (header included). A project name over 127 bytes is cut to 127: its size
// field is an int8.
std::vector<std::uint8_t> encode_version_message(const VersionMessage& message);

// `payload`: a type-20 package's payload (decode_package's). Errors: not a version message
// (another robot message type), a project-name size that is negative or past the end, fields
// missing.
Decoded<VersionMessage> decode_version_message(std::span<const std::uint8_t> payload);

}  // namespace testbed::protocols::primary
