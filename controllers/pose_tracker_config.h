#pragma once
// The pose tracker's section of a scenario (controller:), beside the trackers. Header-only, the
// schema's way (scenario/scenario.h aggregates it); it includes nothing but the schema's checks.
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/checks.h"

namespace testbed::controllers {

// The tool-pose controller (seed 1, section 4) and its gains.
struct ControllerConfig {
  std::string type =
      "differential_ik";            // differential_ik | ik | resolved_rate | jacobian_transpose
  double position_gain_1_s = 20.0;  // differential_ik, resolved_rate: K on the position error
  double rotation_gain_1_s = 20.0;  // differential_ik, resolved_rate: K on the rotation error
  double damping_m = 1e-3;          // differential_ik: damped least squares
  // jacobian_transpose: K_p in qd = K J^T xi, rad / (s m^2) on the position error (the rotation
  // error uses rotation_gain_1_s); and whether to add the path velocity feed-forward (the seed's
  // controller has none).
  double jacobian_transpose_gain = 100.0;
  bool jacobian_transpose_feed_forward = false;
  template <class V>
  void visit(V& v) {
    v.field(
        "type", type,
        scenario::checks::one_of({"differential_ik", "ik", "resolved_rate", "jacobian_transpose"}));
    v.field("position_gain_1_s", position_gain_1_s, scenario::checks::in_range(0.0, 1000.0));
    v.field("rotation_gain_1_s", rotation_gain_1_s, scenario::checks::in_range(0.0, 1000.0));
    v.field("damping_m", damping_m, scenario::checks::in_range(0.0, 1.0));
    v.field("jacobian_transpose_gain", jacobian_transpose_gain,
            scenario::checks::in_range(0.0, 1e5));
    v.field("jacobian_transpose_feed_forward", jacobian_transpose_feed_forward);
  }
};

}  // namespace testbed::controllers
