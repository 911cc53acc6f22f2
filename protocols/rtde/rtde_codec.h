#pragma once
// RTDE packages, bytes <-> structs, for both ends (hal/ur's client and virtual/ur's server).
// No sockets here: a stream reader finds package boundaries with package_size() and hands one
// package's bytes to decode_package().
//
// Layout (UR's RTDE guide): uint16 size (the whole package, header included) + uint8 type +
// payload, big-endian. Protocol version 2 adds the output frequency to the output setup, recipe
// ids to the setup replies and data packages, and source/level to text messages; version 1
// has neither and always streams at the controller's full rate.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "protocols/rtde/rtde_fields.h"
#include "protocols/wire/byte_io.h"

namespace testbed::protocols::rtde {

using wire::Bytes;
using wire::ByteSpan;
using WireError = wire::WireError;

enum class PackageType : std::uint8_t {
  request_protocol_version = 'V',
  get_urcontrol_version = 'v',
  text_message = 'M',
  data_package = 'U',
  setup_outputs = 'O',
  setup_inputs = 'I',
  start = 'S',
  pause = 'P',
};
std::optional<PackageType> package_type(std::uint8_t byte);
const char* to_string(PackageType t);

constexpr std::size_t kHeaderSize = 3;
constexpr std::size_t kMaxNameListBytes = 2048;  // the guide's limit on a recipe's name list

struct Package {
  PackageType type;
  Bytes payload;
};

// The size field of a package header (3 bytes); throws WireError when it is smaller than the
// header itself (a stream that says so is out of step and must be dropped).
std::size_t package_size(ByteSpan header);
Bytes encode_package(PackageType type, ByteSpan payload);
// Exactly one package; throws WireError (size field and length disagree, unknown type).
Package decode_package(ByteSpan bytes);

// --- The messages, one struct each. encode_* gives the whole package; parse_* takes a
// payload and throws WireError on anything malformed (short, extra bytes, bad names).
struct ProtocolVersionRequest {
  std::uint16_t version = 2;
};
Bytes encode(const ProtocolVersionRequest& m);
ProtocolVersionRequest parse_protocol_version_request(ByteSpan payload);

// Replies that are one "accepted" byte (version, start, pause).
Bytes encode_accepted(PackageType type, bool accepted);
bool parse_accepted(ByteSpan payload);

struct ControllerVersion {
  std::uint32_t major = 0, minor = 0, bugfix = 0, build = 0;
};
Bytes encode_get_version_request();
Bytes encode(const ControllerVersion& v);
ControllerVersion parse_controller_version(ByteSpan payload);

struct SetupOutputsRequest {
  double frequency_hz = 125.0;  // protocol 2 only
  std::vector<std::string> names;
};
Bytes encode(const SetupOutputsRequest& m, int protocol_version);
SetupOutputsRequest parse_setup_outputs_request(ByteSpan payload, int protocol_version);

struct SetupInputsRequest {
  std::vector<std::string> names;
};
Bytes encode(const SetupInputsRequest& m);
SetupInputsRequest parse_setup_inputs_request(ByteSpan payload);

// The reply to either setup: a recipe id (protocol 2; 0 means the recipe was refused) and one
// type name per field, "NOT_FOUND" or "IN_USE" where the controller cannot serve it.
struct SetupReply {
  std::uint8_t recipe_id = 0;
  std::vector<std::string> types;
  // The types as FieldTypes when every one is a real type.
  std::optional<std::vector<FieldType>> field_types() const;
};
Bytes encode(const SetupReply& m, PackageType type, int protocol_version);
SetupReply parse_setup_reply(ByteSpan payload, int protocol_version);

struct TextMessage {
  enum Level : std::uint8_t { exception = 0, error = 1, warning = 2, info = 3 };
  std::string message;
  std::string source;
  std::uint8_t level = info;
};
Bytes encode(const TextMessage& m);
TextMessage parse_text_message(ByteSpan payload);

// A data package of a recipe: the values in recipe order. Protocol 2 prefixes the recipe id;
// input packages from a client always carry it.
struct Recipe {
  std::uint8_t id = 0;
  std::vector<std::string> names;
  std::vector<FieldType> types;
  std::size_t payload_bytes() const;          // the fields alone
  int index_of(std::string_view name) const;  // -1 when absent
};
Bytes encode_data(const Recipe& recipe, const std::vector<Value>& values, bool with_recipe_id);
// Reads the recipe id (when present) and checks it against `recipe`; values in recipe order.
std::vector<Value> parse_data(const Recipe& recipe, ByteSpan payload, bool with_recipe_id);
// The recipe id of a data package's payload (protocol 2), to pick its recipe; throws when empty.
std::uint8_t data_recipe_id(ByteSpan payload);

// A comma-separated name list, as clients send it: a trailing comma (ur_rtde sends one) is
// allowed, empty names between commas and names with spaces are not.
std::vector<std::string> split_names(std::string_view list);
std::string join_names(const std::vector<std::string>& names);

}  // namespace testbed::protocols::rtde
