#include "hal/backends/rows.h"
#include "hal/command/command_fingerprint_sensor.h"

namespace testbed::hal::backends {

Backend command_row() {
  Backend b;
  b.name = command::CommandConfig::kName;
  b.summary =
      "Fingerprint sensors only: a vendor's capture tool run as an external program, `program "
      "args... --sensor <id> --out <file.pgm>`, exit 0 once it wrote the image (8-bit binary "
      "PGM).";
  b.make_fingerprint_sensor = [](const DeviceUse& use,
                                 const BuiltArm&) -> std::shared_ptr<FingerprintSensor> {
    return std::make_shared<command::CommandFingerprintSensor>(
        "fingerprint", command::CommandFingerprintConfig{use.section<command::CommandConfig>(),
                                                         use.cell.fingerprint_sensor_ids,
                                                         use.cell.fingerprint_work_dir});
  };
  return b;
}

}  // namespace testbed::hal::backends
