#pragma once
// One progress line per ended run (a bar, counts and an ETA), on stdout so it shows in a
// terminal and in a Slurm or CI log alike.
#include <chrono>
#include <string>

namespace testbed::sweep {

class SweepProgress {
 public:
  // `total`: runs in the sweep; `already_done`: skipped as finished; `to_run`: started now.
  SweepProgress(int total, int already_done, int to_run);
  void run_ended(int index, const std::string& label, bool ok, int exit_code, double wall_s,
                 int running);

 private:
  int total_, done_, to_run_, ended_ = 0, failed_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// "1:05" / "12 s"
std::string format_duration(double seconds);

}  // namespace testbed::sweep
