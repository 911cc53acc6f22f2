#pragma once
// Backend `command` of the fingerprint sensors: the plug-in point for a vendor's capture tool.
// A capture runs
//   <program> <args...> --sensor <id> --out <dir>/capture_<n>.pgm
// and waits (at most timeout_s) for it to exit 0 having written the image: binary PGM (P5,
// 8-bit), the one format simple enough for any tool to write without a library. The tool
// waits for the finger itself (the vendor APIs block in their capture call), so
// finger_present() is always true. A tool that fails, times out or writes no readable image is
// a capture error naming the command and its exit status.
#include <string>
#include <vector>

#include "hal/command/command_config.h"
#include "hal/fingerprint_sensor.h"

namespace testbed::hal::command {

// The sensor's configuration: its scenario section, and what the bench adds.
struct CommandFingerprintConfig : CommandConfig {
  std::vector<std::string> sensor_ids;
  std::string work_dir = "/tmp";  // where the tool writes its images
};

// Reads a binary PGM (P5, maxval <= 255); false with a reason when it is not one.
bool read_pgm(const std::string& path, FingerprintImage& image, std::string& error);

class CommandFingerprintSensor : public FingerprintSensor {
 public:
  CommandFingerprintSensor(std::string name, CommandFingerprintConfig config);
  std::vector<std::string> sensor_ids() const override { return config_.sensor_ids; }
  Result finger_present(const std::string& sensor_id, bool& present) override;
  Result capture(const std::string& sensor_id, FingerprintImage& image) override;

 protected:
  Result on_configure() override;

 private:
  CommandFingerprintConfig config_;
  int captures_ = 0;
};

}  // namespace testbed::hal::command
