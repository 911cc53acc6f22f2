#pragma once
// The live view of a run folder while the run writes it: log.csv's new rows become force
// samples (time, force, reference) and the phase; captures.csv's new rows become captures
// (index, sensor, force at capture, pose, the image's URL); ink.csv's new rows become ink on
// the paper (paper frame, mm); the newest still in frames/ becomes the camera frame. Each
// poll publishes what is new as events; everything kept for a page that connects later is
// bounded (decimated when long).
#include <array>
#include <chrono>
#include <deque>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "console/csv_tail.h"
#include "console/event_hub.h"

namespace testbed::console {

struct PaperFrame {
  double center_x_m = 0.0, center_y_m = 0.0, yaw_rad = 0.0;
};

class RunTail {
 public:
  static constexpr std::size_t kMaxSamplesPerEvent = 400;
  static constexpr std::size_t kKeptSamples = 6000;
  static constexpr std::size_t kKeptCaptures = 1000;
  static constexpr std::size_t kKeptInk = 20000;

  // url_prefix: where the console serves this run folder (/runs/<name>/).
  RunTail(std::filesystem::path run_dir, std::string url_prefix, EventHub& hub,
          PaperFrame paper = {});
  // Reads what is new and publishes it. Called from one thread.
  void poll();
  // What a page that connects now needs to catch up (bounded).
  nlohmann::json snapshot() const;
  long rows_seen() const;

 private:
  void poll_log();
  void poll_captures();
  void poll_ink();
  void poll_frames();

  std::filesystem::path dir_;
  std::string url_prefix_;
  EventHub& hub_;
  PaperFrame paper_;
  CsvTail log_, captures_, ink_;
  std::chrono::steady_clock::time_point last_frames_poll_{};
  std::string last_frame_;

  mutable std::mutex mutex_;
  std::deque<std::array<double, 3>> samples_;  // t_s, force_N, reference_N (NaN: none)
  std::deque<nlohmann::json> capture_list_;
  std::deque<std::array<double, 3>> ink_points_;  // stroke, x_mm, y_mm (paper frame)
  double t_last_s_ = 0.0;
  double phase_ = -1.0;
  long rows_ = 0;
  std::string frame_url_;
};

}  // namespace testbed::console
