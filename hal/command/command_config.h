#pragma once
// Backend `command`'s section, `devices.fingerprint.command`.
#include <string>
#include <vector>

#include "scenario/checks.h"

namespace testbed::hal::command {

namespace checks = scenario::checks;

// Fingerprint sensors through a vendor capture tool run as an external program,
// `program args... --sensor <id> --out <file.png|pgm>`, which exits 0 once it wrote the image.
struct CommandConfig {
  static constexpr const char* kName = "command";
  std::string program;  // absolute, or found on PATH
  std::vector<std::string> args;
  double timeout_s = 10.0;
  template <class V>
  void visit(V& v) {
    v.field("program", program);
    v.field("args", args);
    v.field("timeout_s", timeout_s, checks::in_range(0.01, 3600.0));
  }
};

}  // namespace testbed::hal::command
