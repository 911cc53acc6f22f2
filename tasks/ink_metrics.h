#pragma once
// What was drawn, measured from the ink alone (paper frame, metres).
#include <vector>

#include "tool/ink_recorder.h"

namespace testbed::tasks {

struct InkMetrics {
  int strokes = 0;
  long samples = 0;
  int single_sample_dropouts = 0;  // contact hops inside a stroke (tool::InkRecorder)
  double length_m = 0.0;           // summed along each stroke
  // Axis-aligned extent on the paper (paper x, paper y) and its centre.
  double extent_x_m = 0.0, extent_y_m = 0.0;
  double center_x_m = 0.0, center_y_m = 0.0;
  double force_mean_N = 0.0, force_max_N = 0.0;
  double z_mean_base_m = 0.0;  // mean height of the ink points (the paper surface)
};

InkMetrics measure_ink(const tool::InkRecorder& ink);

}  // namespace testbed::tasks
