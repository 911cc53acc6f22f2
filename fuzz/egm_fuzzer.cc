// libFuzzer target: EGM datagrams as a robot or a peer on the PC's port could send them. Both
// decoders (EgmRobot, EgmSensor) must give a message or an EgmError, never a crash, a read past
// the input or another exception; whatever decodes must encode and decode again to the same
// values (the codec's SI conversion is invertible within the datagram's limits).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "protocols/egm/egm_codec.h"

namespace egm = testbed::protocols::egm;

namespace {

void same_joints(const egm::Joints& a, const egm::Joints& b) {
  for (int i = 0; i < 6; ++i) {
    // Degrees -> radians -> degrees rounds in the last bit at most.
    if (std::abs(a[i] - b[i]) > 1e-12 * (1.0 + std::abs(a[i]))) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const egm::ByteSpan bytes(data, size);
  try {
    const egm::RobotMessage m = egm::decode_robot(bytes);
    try {
      const egm::RobotMessage again = egm::decode_robot(egm::encode(m));
      if (again.seqno != m.seqno || again.motor_state != m.motor_state ||
          again.rapid_state != m.rapid_state || again.force_active != m.force_active ||
          again.force.has_value() != m.force.has_value()) {
        std::abort();
      }
      same_joints(again.q_rad, m.q_rad);
    } catch (const egm::EgmError&) {
      // A decoded message can be too big to encode within the limit (unknown fields dropped
      // make it smaller, Euler angles make it bigger): refused, not crashed.
    }
  } catch (const egm::EgmError&) {
  }
  try {
    const egm::SensorMessage s = egm::decode_sensor(bytes);
    const egm::SensorMessage again = egm::decode_sensor(egm::encode(s));
    if (again.seqno != s.seqno || again.qd_rad_s.has_value() != s.qd_rad_s.has_value()) {
      std::abort();
    }
    same_joints(again.q_rad, s.q_rad);
  } catch (const egm::EgmError&) {
  }
  return 0;
}
