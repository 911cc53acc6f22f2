#pragma once
// Progress of checking a sweep's runs before any starts (`testbed sweep validate`, `plan`,
// `run`, `submit`): each run's scenario is prepared as `testbed validate` does, 0.6-1.3 ms a
// run, so 1,000,000 runs (kMaxRuns) take 10-20 minutes. Silent when that is quick; once it
// has taken `every`, one line per `every` on stderr (stdout stays the command's answer), and
// a closing line with the total time.
#include <chrono>
#include <cstdio>

namespace testbed::sweep {

class ValidationProgress {
 public:
  explicit ValidationProgress(int total, std::FILE* out = stderr,
                              std::chrono::milliseconds every = std::chrono::seconds(1));
  ~ValidationProgress();  // the closing line, if any progress line was printed
  ValidationProgress(const ValidationProgress&) = delete;
  ValidationProgress& operator=(const ValidationProgress&) = delete;

  // `checked` runs are checked so far.
  void checked(int checked);
  int lines_printed() const { return lines_; }

 private:
  int total_, checked_ = 0, lines_ = 0;
  std::FILE* out_;
  std::chrono::steady_clock::duration every_;
  std::chrono::steady_clock::time_point start_, next_line_;
};

}  // namespace testbed::sweep
