#include "protocols/primary/package.h"

#include "protocols/wire/byte_io.h"

namespace testbed::protocols::primary {

Decoded<Package> decode_package(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < kPackageHeaderSize) {
    return Decoded<Package>::fail("package header needs 5 bytes, got " +
                                  std::to_string(bytes.size()));
  }
  // The 5 bytes are there (checked above): the reader cannot throw.
  wire::ByteReader reader(bytes);
  const auto size = reader.get<std::int32_t>();
  const auto type = reader.get<std::uint8_t>();
  if (size < static_cast<std::int32_t>(kPackageHeaderSize)) {
    return Decoded<Package>::fail("package size " + std::to_string(size) +
                                  " is below the 5-byte header");
  }
  if (static_cast<std::size_t>(size) > bytes.size()) {
    return Decoded<Package>::fail("package size " + std::to_string(size) + " is larger than the " +
                                  std::to_string(bytes.size()) + " bytes given");
  }
  const auto whole = static_cast<std::size_t>(size);
  return Decoded<Package>::ok(
      {type, bytes.subspan(kPackageHeaderSize, whole - kPackageHeaderSize), whole});
}

std::vector<std::uint8_t> encode_package(PackageType type, std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> bytes;
  wire::ByteWriter writer(bytes);
  writer.put(static_cast<std::int32_t>(kPackageHeaderSize + payload.size()));
  writer.put(static_cast<std::uint8_t>(type));
  bytes.insert(bytes.end(), payload.begin(), payload.end());
  return bytes;
}

}  // namespace testbed::protocols::primary
