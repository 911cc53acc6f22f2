#include "sweep/validation_progress.h"

#include <fmt/format.h>

#include "sweep/sweep_progress.h"

namespace testbed::sweep {

using Clock = std::chrono::steady_clock;

ValidationProgress::ValidationProgress(int total, std::FILE* out, std::chrono::milliseconds every)
    : total_(total), out_(out), every_(every), start_(Clock::now()), next_line_(start_ + every_) {}

ValidationProgress::~ValidationProgress() {
  if (lines_ == 0) return;
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start_).count();
  fmt::print(out_, "validating: {} of {} runs checked in {}\n", checked_, total_,
             format_duration(elapsed_s));
  std::fflush(out_);
}

void ValidationProgress::checked(int checked) {
  checked_ = checked;
  const auto now = Clock::now();
  if (now < next_line_ || checked <= 0) return;
  next_line_ = now + every_;
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  const double left_s = elapsed_s / checked * (total_ - checked);
  fmt::print(out_, "validating: {} of {} runs checked ({:.1f} %), about {} left\n", checked, total_,
             100.0 * checked / std::max(1, total_), format_duration(left_s));
  std::fflush(out_);
  ++lines_;
}

}  // namespace testbed::sweep
