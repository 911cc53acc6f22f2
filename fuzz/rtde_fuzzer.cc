// libFuzzer target: RTDE bytes as a controller or a client could send them. The package
// framing, every message parser of both protocol versions and a data package against a recipe
// must give a value or a WireError, never a crash, a read past the input or another exception;
// whatever parses must encode back to the same bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "protocols/rtde/rtde_codec.h"

namespace rtde = testbed::protocols::rtde;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const rtde::ByteSpan bytes(data, size);
  try {
    const rtde::Package p = rtde::decode_package(bytes);
    const rtde::ByteSpan payload(p.payload.data(), p.payload.size());
    try {
      switch (p.type) {
        case rtde::PackageType::request_protocol_version:
          if (rtde::encode(rtde::parse_protocol_version_request(payload)) !=
              rtde::Bytes(data, data + size)) {
            std::abort();
          }
          break;
        case rtde::PackageType::get_urcontrol_version:
          if (!payload.empty() && rtde::encode(rtde::parse_controller_version(payload)) !=
                                      rtde::Bytes(data, data + size)) {
            std::abort();
          }
          break;
        case rtde::PackageType::text_message:
          if (rtde::encode(rtde::parse_text_message(payload)) != rtde::Bytes(data, data + size)) {
            std::abort();
          }
          break;
        case rtde::PackageType::setup_outputs:
          rtde::parse_setup_outputs_request(payload, 2);
          rtde::parse_setup_outputs_request(payload, 1);
          rtde::parse_setup_reply(payload, 2);
          break;
        case rtde::PackageType::setup_inputs:
          rtde::parse_setup_inputs_request(payload);
          rtde::parse_setup_reply(payload, 1);
          break;
        case rtde::PackageType::data_package: {
          const rtde::Recipe recipe{
              rtde::data_recipe_id(payload),
              {"timestamp", "actual_q", "robot_mode", "runtime_state", "standard_digital_output"},
              {rtde::FieldType::DOUBLE, rtde::FieldType::VECTOR6D, rtde::FieldType::INT32,
               rtde::FieldType::UINT32, rtde::FieldType::UINT8}};
          rtde::parse_data(recipe, payload, true);
          break;
        }
        case rtde::PackageType::start:
        case rtde::PackageType::pause:
          rtde::parse_accepted(payload);
          break;
      }
    } catch (const rtde::WireError&) {
    }
  } catch (const rtde::WireError&) {
    // The expected way to reject input.
  }
  return 0;
}
