#include "sweep/sweep_progress.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

namespace testbed::sweep {

std::string format_duration(double seconds) {
  const long s = std::lround(seconds);
  if (s < 60) return fmt::format("{} s", s);
  if (s < 3600) return fmt::format("{}:{:02d}", s / 60, s % 60);
  return fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
}

SweepProgress::SweepProgress(int total, int already_done, int to_run)
    : total_(total),
      done_(already_done),
      to_run_(to_run),
      start_(std::chrono::steady_clock::now()) {}

void SweepProgress::run_ended(int index, const std::string& label, bool ok, int exit_code,
                              double wall_s, int running) {
  ++ended_;
  ++done_;
  if (!ok) ++failed_;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // Runs end at the rate seen so far in this session (runs in parallel included).
  const double eta = elapsed / ended_ * (to_run_ - ended_);
  constexpr int kWidth = 20;
  const int filled = total_ > 0 ? done_ * kWidth / total_ : kWidth;
  fmt::print("[{}{}] {:>{}}/{} run {:04d} {} {:.1f} s  ({} running, {} failed) ETA {}  {}\n",
             std::string(static_cast<size_t>(filled), '#'),
             std::string(static_cast<size_t>(kWidth - filled), '.'), done_,
             fmt::format("{}", total_).size(), total_, index,
             ok ? "ok" : fmt::format("FAILED (exit {})", exit_code), wall_s, running, failed_,
             format_duration(eta), label);
  std::fflush(stdout);
}

}  // namespace testbed::sweep
