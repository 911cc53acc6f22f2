#pragma once
// The force reference of an experiment as a function of time since force control began:
// a step, a square wave (thesis figure 3.3) or the random two-level steps of the thesis's
// identification experiment (sysid/experiment.h). Knows its own step instants, so metrics can
// be taken per step.
#include <cstdint>
#include <vector>

#include "scenario/scenario.h"

namespace testbed::tasks {

struct ForceStep {
  double t_s = 0.0;  // since force control began
  double from_N = 0.0;
  double to_N = 0.0;
};

class ForceReferenceProfile {
 public:
  // rate_hz: the control rate (random holds are whole samples); duration_s: how long it runs.
  // Throws std::invalid_argument for min_hold_s > max_hold_s or equal step levels.
  ForceReferenceProfile(const scenario::ForceReferenceConfig& config, double rate_hz,
                        double duration_s, std::uint32_t seed);

  double at(double t_s) const;  // reference (N) at t_s since force control began
  const std::vector<ForceStep>& steps() const { return steps_; }
  double max_N() const;

 private:
  scenario::ForceReferenceConfig config_;
  std::vector<ForceStep> steps_;
};

}  // namespace testbed::tasks
