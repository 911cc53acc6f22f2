#pragma once
// A one-line progress bar on stderr, only when stderr is a terminal and the run is long enough
// to need one; silent otherwise (CI logs stay clean).
#include <chrono>
#include <string>

namespace testbed::app {

class ProgressBar {
 public:
  ProgressBar();
  void update(double t_s, double expected_end_s);
  void finish();

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace testbed::app
