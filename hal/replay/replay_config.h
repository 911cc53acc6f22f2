#pragma once
// Backend `replay`: a recorded run's log.csv played back as the devices' states, so a run
// recorded on hardware can be re-analysed, re-reported and watched without the robot. The arm's
// section names the recording and how it is paced; a replayed sensor reads its column of the
// same recording. Header only (the scenario schema includes it).
#include <string>

#include "scenario/checks.h"

namespace testbed::hal::replay {

struct ReplayBackendConfig {
  static constexpr const char* kName = "replay";
  // The arm: the recording, a log.csv written by `testbed run` (absolute, or relative to the
  // scenario file). Required for the arm; a sensor leaves it empty (it reads the arm's).
  std::string log;
  // The arm: pace the loop by the recording's own timestamps on the wall clock (as the robot's
  // controller paced it: for watching in the console); false steps through the rows as fast as
  // the loop runs (for re-analysis).
  bool real_time = false;
  // A sensor: the recording's column it reads (its force along the sensor frame's z, N); empty:
  // the device's own (tool_force_N, plate_force_N, wrist_force_z_N).
  std::string column;
  template <class V>
  void visit(V& v) {
    v.field("log", log);
    v.field("real_time", real_time);
    v.field("column", column);
  }
};

}  // namespace testbed::hal::replay
