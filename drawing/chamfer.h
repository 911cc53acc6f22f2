#pragma once
// How close a drawing came: the symmetric chamfer distance between the ink and the target
// (the image's pruned skeleton on the paper), both sampled densely along their polylines.
#include <vector>

#include "drawing/placement.h"

namespace testbed::drawing {

struct ChamferResult {
  double mean_m = 0.0;  // (mean ink->target + mean target->ink) / 2
  double p95_m = 0.0;   // 95th percentile of both directions' distances together
  double ink_to_target_mean_m = 0.0, target_to_ink_mean_m = 0.0;
  double max_m = 0.0;
  double target_covered_fraction = 0.0;  // target samples within coverage_radius_m of ink
  size_t ink_samples = 0, target_samples = 0;
};

// Polylines resampled at sample_step_m (single points count as they are). Both sets must be
// non-empty (std::invalid_argument otherwise).
ChamferResult chamfer_distance(const std::vector<PaperStroke>& ink,
                               const std::vector<PaperStroke>& target, double sample_step_m,
                               double coverage_radius_m);

// Points every step_m along each polyline, ends included.
std::vector<Eigen::Vector2d> resample(const std::vector<PaperStroke>& polylines, double step_m);

}  // namespace testbed::drawing
