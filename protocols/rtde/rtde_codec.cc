#include "protocols/rtde/rtde_codec.h"

#include <fmt/format.h>

namespace testbed::protocols::rtde {

namespace {

using wire::ByteReader;
using wire::ByteWriter;

Bytes with_header(PackageType type, const Bytes& payload) {
  return encode_package(type, ByteSpan(payload.data(), payload.size()));
}

void expect_end(const ByteReader& r, const char* what) {
  if (r.remaining() != 0) {
    throw WireError(fmt::format("{}: {} unexpected bytes at the end", what, r.remaining()));
  }
}

template <class Array>
void put_array(ByteWriter& w, const Array& a) {
  for (const auto x : a) w.put(x);
}

template <class Array>
Array get_array(ByteReader& r) {
  Array a{};
  for (auto& x : a) x = r.get<typename Array::value_type>();
  return a;
}

void put_value(ByteWriter& w, const Value& v) {
  std::visit(
      [&w](const auto& x) {
        using X = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<X, bool>) {
          w.put<std::uint8_t>(x ? 1 : 0);
        } else if constexpr (std::is_arithmetic_v<X>) {
          w.put(x);
        } else {
          put_array(w, x);
        }
      },
      v);
}

Value get_value(ByteReader& r, FieldType t) {
  switch (t) {
    case FieldType::BOOL:
      return r.get<std::uint8_t>() != 0;
    case FieldType::UINT8:
      return r.get<std::uint8_t>();
    case FieldType::UINT32:
      return r.get<std::uint32_t>();
    case FieldType::UINT64:
      return r.get<std::uint64_t>();
    case FieldType::INT32:
      return r.get<std::int32_t>();
    case FieldType::DOUBLE:
      return r.get<double>();
    case FieldType::VECTOR3D:
      return get_array<Vector3d>(r);
    case FieldType::VECTOR6D:
      return get_array<Vector6d>(r);
    case FieldType::VECTOR6INT32:
      return get_array<Vector6i>(r);
    case FieldType::VECTOR6UINT32:
      return get_array<Vector6u>(r);
  }
  throw WireError("unknown field type");
}

std::string checked_name_list(const std::vector<std::string>& names) {
  std::string list = join_names(names);
  if (list.size() > kMaxNameListBytes) {
    throw WireError(fmt::format("name list of {} bytes is over RTDE's limit of {}", list.size(),
                                kMaxNameListBytes));
  }
  return list;
}

}  // namespace

std::optional<PackageType> package_type(std::uint8_t byte) {
  switch (byte) {
    case 'V':
    case 'v':
    case 'M':
    case 'U':
    case 'O':
    case 'I':
    case 'S':
    case 'P':
      return static_cast<PackageType>(byte);
    default:
      return std::nullopt;
  }
}

const char* to_string(PackageType t) {
  switch (t) {
    case PackageType::request_protocol_version:
      return "request protocol version";
    case PackageType::get_urcontrol_version:
      return "get URControl version";
    case PackageType::text_message:
      return "text message";
    case PackageType::data_package:
      return "data package";
    case PackageType::setup_outputs:
      return "setup outputs";
    case PackageType::setup_inputs:
      return "setup inputs";
    case PackageType::start:
      return "start";
    case PackageType::pause:
      return "pause";
  }
  return "?";
}

std::size_t package_size(ByteSpan header) {
  if (header.size() < kHeaderSize) throw WireError("RTDE header: fewer than 3 bytes");
  const std::size_t size = (std::size_t{header[0]} << 8) | header[1];
  if (size < kHeaderSize) {
    throw WireError(fmt::format("RTDE header: size {} is smaller than the header", size));
  }
  return size;
}

Bytes encode_package(PackageType type, ByteSpan payload) {
  const std::size_t size = kHeaderSize + payload.size();
  if (size > 0xFFFF) throw WireError(fmt::format("RTDE package of {} bytes: over 65535", size));
  Bytes out;
  out.reserve(size);
  ByteWriter w(out);
  w.put(static_cast<std::uint16_t>(size));
  w.put(static_cast<std::uint8_t>(type));
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

Package decode_package(ByteSpan bytes) {
  const std::size_t size = package_size(bytes);
  if (size != bytes.size()) {
    throw WireError(
        fmt::format("RTDE package: size field says {} bytes, {} given", size, bytes.size()));
  }
  const auto type = package_type(bytes[2]);
  if (!type) throw WireError(fmt::format("RTDE package: unknown type {}", int{bytes[2]}));
  return {*type, Bytes(bytes.begin() + kHeaderSize, bytes.end())};
}

Bytes encode(const ProtocolVersionRequest& m) {
  Bytes p;
  ByteWriter(p).put(m.version);
  return with_header(PackageType::request_protocol_version, p);
}

ProtocolVersionRequest parse_protocol_version_request(ByteSpan payload) {
  ByteReader r(payload);
  ProtocolVersionRequest m{r.get<std::uint16_t>()};
  expect_end(r, "protocol version request");
  return m;
}

Bytes encode_accepted(PackageType type, bool accepted) {
  const Bytes p{static_cast<std::uint8_t>(accepted ? 1 : 0)};
  return with_header(type, p);
}

bool parse_accepted(ByteSpan payload) {
  ByteReader r(payload);
  const bool accepted = r.get<std::uint8_t>() != 0;
  expect_end(r, "accepted reply");
  return accepted;
}

Bytes encode_get_version_request() { return with_header(PackageType::get_urcontrol_version, {}); }

Bytes encode(const ControllerVersion& v) {
  Bytes p;
  ByteWriter w(p);
  w.put(v.major);
  w.put(v.minor);
  w.put(v.bugfix);
  w.put(v.build);
  return with_header(PackageType::get_urcontrol_version, p);
}

ControllerVersion parse_controller_version(ByteSpan payload) {
  ByteReader r(payload);
  ControllerVersion v;
  v.major = r.get<std::uint32_t>();
  v.minor = r.get<std::uint32_t>();
  v.bugfix = r.get<std::uint32_t>();
  v.build = r.get<std::uint32_t>();
  expect_end(r, "URControl version");
  return v;
}

Bytes encode(const SetupOutputsRequest& m, int protocol_version) {
  Bytes p;
  ByteWriter w(p);
  if (protocol_version >= 2) w.put(m.frequency_hz);
  w.put_bytes(checked_name_list(m.names));
  return with_header(PackageType::setup_outputs, p);
}

SetupOutputsRequest parse_setup_outputs_request(ByteSpan payload, int protocol_version) {
  ByteReader r(payload);
  SetupOutputsRequest m;
  if (protocol_version >= 2) m.frequency_hz = r.get<double>();
  if (r.remaining() > kMaxNameListBytes) {
    throw WireError(fmt::format("setup outputs: name list of {} bytes is over RTDE's limit of {}",
                                r.remaining(), kMaxNameListBytes));
  }
  m.names = split_names(r.rest());
  return m;
}

Bytes encode(const SetupInputsRequest& m) {
  Bytes p;
  ByteWriter(p).put_bytes(checked_name_list(m.names));
  return with_header(PackageType::setup_inputs, p);
}

SetupInputsRequest parse_setup_inputs_request(ByteSpan payload) {
  if (payload.size() > kMaxNameListBytes) {
    throw WireError(fmt::format("setup inputs: name list of {} bytes is over RTDE's limit of {}",
                                payload.size(), kMaxNameListBytes));
  }
  ByteReader r(payload);
  return {split_names(r.rest())};
}

std::optional<std::vector<FieldType>> SetupReply::field_types() const {
  std::vector<FieldType> out;
  for (const std::string& t : types) {
    const auto ft = type_from_name(t);
    if (!ft) return std::nullopt;
    out.push_back(*ft);
  }
  return out;
}

Bytes encode(const SetupReply& m, PackageType type, int protocol_version) {
  Bytes p;
  ByteWriter w(p);
  if (protocol_version >= 2) w.put(m.recipe_id);
  w.put_bytes(join_names(m.types));
  return with_header(type, p);
}

SetupReply parse_setup_reply(ByteSpan payload, int protocol_version) {
  ByteReader r(payload);
  SetupReply m;
  if (protocol_version >= 2) m.recipe_id = r.get<std::uint8_t>();
  const std::string types = r.rest();
  if (!types.empty()) m.types = split_names(types);
  return m;
}

Bytes encode(const TextMessage& m) {
  if (m.message.size() > 255 || m.source.size() > 255) {
    throw WireError("text message: message and source are at most 255 bytes each");
  }
  Bytes p;
  ByteWriter w(p);
  w.put(static_cast<std::uint8_t>(m.message.size()));
  w.put_bytes(m.message);
  w.put(static_cast<std::uint8_t>(m.source.size()));
  w.put_bytes(m.source);
  w.put(m.level);
  return with_header(PackageType::text_message, p);
}

TextMessage parse_text_message(ByteSpan payload) {
  ByteReader r(payload);
  TextMessage m;
  m.message = r.get_string(r.get<std::uint8_t>());
  m.source = r.get_string(r.get<std::uint8_t>());
  m.level = r.get<std::uint8_t>();
  if (m.level > TextMessage::info) {
    throw WireError(fmt::format("text message: level {} is not 0-3", int{m.level}));
  }
  expect_end(r, "text message");
  return m;
}

std::size_t Recipe::payload_bytes() const {
  std::size_t n = 0;
  for (const FieldType t : types) n += type_size(t);
  return n;
}

int Recipe::index_of(std::string_view name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

Bytes encode_data(const Recipe& recipe, const std::vector<Value>& values, bool with_recipe_id) {
  if (values.size() != recipe.types.size()) {
    throw WireError(fmt::format("data package: {} values for a recipe of {} fields", values.size(),
                                recipe.types.size()));
  }
  Bytes p;
  p.reserve(1 + recipe.payload_bytes());
  ByteWriter w(p);
  if (with_recipe_id) w.put(recipe.id);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (type_of(values[i]) != recipe.types[i]) {
      throw WireError(fmt::format("data package: field {} is {}, the recipe says {}",
                                  recipe.names[i], type_name(type_of(values[i])),
                                  type_name(recipe.types[i])));
    }
    put_value(w, values[i]);
  }
  return with_header(PackageType::data_package, p);
}

std::uint8_t data_recipe_id(ByteSpan payload) {
  if (payload.empty()) throw WireError("data package: empty (no recipe id)");
  return payload[0];
}

std::vector<Value> parse_data(const Recipe& recipe, ByteSpan payload, bool with_recipe_id) {
  ByteReader r(payload);
  if (with_recipe_id) {
    const auto id = r.get<std::uint8_t>();
    if (id != recipe.id) {
      throw WireError(
          fmt::format("data package for recipe {}, expected {}", int{id}, int{recipe.id}));
    }
  }
  if (r.remaining() != recipe.payload_bytes()) {
    throw WireError(fmt::format("data package: {} bytes of fields, recipe {} has {}", r.remaining(),
                                int{recipe.id}, recipe.payload_bytes()));
  }
  std::vector<Value> values;
  values.reserve(recipe.types.size());
  for (const FieldType t : recipe.types) values.push_back(get_value(r, t));
  return values;
}

std::vector<std::string> split_names(std::string_view list) {
  std::vector<std::string> names;
  if (!list.empty() && list.back() == ',') list.remove_suffix(1);
  std::size_t start = 0;
  for (std::size_t k = 0; k <= list.size(); ++k) {
    if (k < list.size() && list[k] != ',') continue;
    const std::string_view name = list.substr(start, k - start);
    if (name.empty()) throw WireError("name list: an empty name");
    for (const char c : name) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) {
        throw WireError("name list: a name with a character other than letters, digits, _");
      }
    }
    names.emplace_back(name);
    start = k + 1;
  }
  return names;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out += ',';
    out += names[i];
  }
  return out;
}

}  // namespace testbed::protocols::rtde
