#include "app/progress_bar.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace testbed::app {

ProgressBar::ProgressBar()
    : enabled_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void ProgressBar::update(double t_s, double expected_end_s) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  // Show only once the run has taken a second, and redraw at most 10 times a second.
  if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100)) {
    return;
  }
  last_ = now;
  const double fraction = expected_end_s > 0 ? std::clamp(t_s / expected_end_s, 0.0, 1.0) : 0.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  fmt::print(stderr, "\r[{}{}] {:3.0f}%  sim t = {:.2f} / {:.2f} s", std::string(filled, '#'),
             std::string(kWidth - filled, ' '), fraction * 100.0, t_s, expected_end_s);
  std::fflush(stderr);
  shown_ = true;
}

void ProgressBar::finish() {
  if (shown_) fmt::print(stderr, "\n");
  shown_ = false;
}

}  // namespace testbed::app
