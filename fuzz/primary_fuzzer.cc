// libFuzzer target: bytes as a UR primary/secondary client reads them (protocols/primary).
// Every package must decode or give an error, never crash or read out of bounds; what decodes
// must encode back to the same bytes (the version message exactly; a robot state to a fixed
// point: its known sub-packages, unknown ones dropped). A mismatch traps.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "protocols/primary/package.h"
#include "protocols/primary/robot_state.h"
#include "protocols/primary/urscript.h"
#include "protocols/primary/version_message.h"

namespace {

using namespace testbed::protocols::primary;

void check_version_message(const Package& package, std::span<const std::uint8_t> bytes) {
  const auto version = decode_version_message(package.payload);
  if (!version) return;
  const std::vector<std::uint8_t> encoded = encode_version_message(*version.value);
  const auto original = bytes.first(package.size);
  if (!std::equal(encoded.begin(), encoded.end(), original.begin(), original.end())) {
    __builtin_trap();
  }
}

void check_robot_state(const Package& package) {
  const auto state = decode_robot_state(package.payload);
  if (!state) return;
  const std::vector<std::uint8_t> once = encode_robot_state(*state.value);
  const auto again = decode_robot_state(std::span(once).subspan(kPackageHeaderSize));
  if (!again || encode_robot_state(*again.value) != once) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::span<const std::uint8_t> rest(data, size);
  looks_like_urscript(std::string_view(reinterpret_cast<const char*>(data), size));
  while (!rest.empty()) {
    const auto package = decode_package(rest);
    if (!package) break;
    if (package.value->type == static_cast<std::uint8_t>(PackageType::robot_message)) {
      check_version_message(*package.value, rest);
    } else if (package.value->type == static_cast<std::uint8_t>(PackageType::robot_state)) {
      check_robot_state(*package.value);
    }
    rest = rest.subspan(package.value->size);
  }
  return 0;
}
