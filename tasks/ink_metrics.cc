#include "tasks/ink_metrics.h"

#include <algorithm>
#include <limits>

namespace testbed::tasks {

InkMetrics measure_ink(const tool::InkRecorder& ink) {
  InkMetrics m;
  const auto& samples = ink.samples();
  m.strokes = samples.empty() ? 0 : ink.stroke_count();
  m.samples = static_cast<long>(samples.size());
  m.single_sample_dropouts = ink.single_sample_dropouts();
  if (samples.empty()) return m;
  for (const auto& stroke : ink.strokes_on_paper()) {
    for (size_t i = 1; i < stroke.size(); ++i) m.length_m += (stroke[i] - stroke[i - 1]).norm();
  }
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x;
  double hi_x = -lo_x, hi_y = -lo_x;
  for (const auto& s : samples) {
    const Eigen::Vector2d p = ink.to_paper(s.p_base_m);
    lo_x = std::min(lo_x, p.x());
    hi_x = std::max(hi_x, p.x());
    lo_y = std::min(lo_y, p.y());
    hi_y = std::max(hi_y, p.y());
    m.force_mean_N += s.force_N;
    m.force_max_N = std::max(m.force_max_N, s.force_N);
    m.z_mean_base_m += s.p_base_m.z();
  }
  const double n = static_cast<double>(samples.size());
  m.force_mean_N /= n;
  m.z_mean_base_m /= n;
  m.extent_x_m = hi_x - lo_x;
  m.extent_y_m = hi_y - lo_y;
  m.center_x_m = (hi_x + lo_x) / 2.0;
  m.center_y_m = (hi_y + lo_y) / 2.0;
  return m;
}

}  // namespace testbed::tasks
