#pragma once
// Framing of the UR primary/secondary interface (TCP 30001/30002). Source: UR "Client Interface"
// document (ClientInterfaces_Primary, CB3 3.x and e-Series 5.x; the same framing in both):
//   int32 messageSize (the whole package, these 5 bytes included) + uint8 messageType + payload.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace testbed::protocols::primary {

inline constexpr std::size_t kPackageHeaderSize = 5;

// messageType values from the Client Interface document.
enum class PackageType : std::uint8_t {
  robot_state = 16,
  robot_message = 20,
  program_state_message = 25,
};

// A decoded value or the reason it could not be decoded; decoders never throw.
template <typename T>
struct Decoded {
  std::optional<T> value;
  std::string error;  // empty when value is set

  static Decoded ok(T v) { return {std::move(v), {}}; }
  static Decoded fail(std::string message) { return {std::nullopt, std::move(message)}; }
  explicit operator bool() const { return value.has_value(); }
};

struct Package {
  std::uint8_t type = 0;                  // a PackageType value, or one this codec does not know
  std::span<const std::uint8_t> payload;  // the bytes after the header, within the input
  std::size_t size = 0;                   // messageSize: bytes of the input this package used
};

// The first package in `bytes` (more bytes may follow it: the next package). Errors: fewer than
// 5 bytes, a size below 5 (negative included), a size larger than the bytes given.
Decoded<Package> decode_package(std::span<const std::uint8_t> bytes);

// Header + payload, messageSize filled in.
std::vector<std::uint8_t> encode_package(PackageType type, std::span<const std::uint8_t> payload);

}  // namespace testbed::protocols::primary
