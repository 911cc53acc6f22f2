#pragma once
// The runs of a sweep: the grid's points (first key slowest) times the random samples, each
// run numbered from 0. Deterministic: the same file gives the same runs in the same order on
// every machine (the random part uses its own generator, not the standard library's
// distributions, whose output differs between implementations), which is what lets a Slurm
// array task find its run by index alone.
#include <string>
#include <utility>
#include <vector>

#include "sweep/sweep_file.h"

namespace testbed::sweep {

struct SweepRun {
  int index = 0;
  std::vector<std::pair<std::string, std::string>> values;  // swept key -> value, in order

  // The run's `--set` overrides: the file's fixed set: first, then the swept values.
  std::vector<std::string> overrides(const SweepFile& sweep) const;
  // "key=value key=value" for listings.
  std::string label() const;
};

std::vector<SweepRun> expand_plan(const SweepFile& sweep);

}  // namespace testbed::sweep
