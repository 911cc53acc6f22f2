#include "console/run_tail.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace testbed::console {

namespace fs = std::filesystem;

namespace {

// JSON has no NaN: null where a quantity is missing.
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

// Rows [0, n) reduced to at most `max` evenly spaced ones, the last always kept.
std::vector<std::size_t> decimate(std::size_t n, std::size_t max) {
  std::vector<std::size_t> idx;
  if (n == 0) return idx;
  if (n <= max) {
    for (std::size_t i = 0; i < n; ++i) idx.push_back(i);
    return idx;
  }
  for (std::size_t k = 0; k < max; ++k) idx.push_back(k * (n - 1) / (max - 1));
  return idx;
}

double field(const std::vector<std::string>& row, int col) {
  return col >= 0 && static_cast<std::size_t>(col) < row.size() ? csv_number(row[col])
                                                                : std::nan("");
}

}  // namespace

RunTail::RunTail(fs::path run_dir, std::string url_prefix, EventHub& hub, PaperFrame paper)
    : dir_(std::move(run_dir)),
      url_prefix_(std::move(url_prefix)),
      hub_(hub),
      paper_(paper),
      log_(dir_ / "log.csv"),
      captures_(dir_ / "captures.csv"),
      ink_(dir_ / "ink.csv") {}

void RunTail::poll() {
  poll_log();
  poll_captures();
  poll_ink();
  // A directory listing twice a second is plenty for a camera still.
  const auto now = std::chrono::steady_clock::now();
  if (now - last_frames_poll_ >= std::chrono::milliseconds(500)) {
    last_frames_poll_ = now;
    poll_frames();
  }
}

void RunTail::poll_log() {
  const auto rows = log_.read_rows();
  if (rows.empty()) return;
  const int t_col = log_.column("t_s");
  int f_col = log_.column("force_measured_N");
  if (f_col < 0) f_col = log_.column("tool_force_N");
  const int r_col = log_.column("force_ref_N");
  const int p_col = log_.column("phase");
  nlohmann::json t = nlohmann::json::array(), f = nlohmann::json::array(),
                 r = nlohmann::json::array();
  const std::vector<std::size_t> keep = decimate(rows.size(), kMaxSamplesPerEvent);
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t i : keep) {
    const std::array<double, 3> s{field(rows[i], t_col), field(rows[i], f_col),
                                  field(rows[i], r_col)};
    t.push_back(num(s[0]));
    f.push_back(num(s[1]));
    r.push_back(num(s[2]));
    samples_.push_back(s);
  }
  // Over the bound, every other kept sample goes: the whole run stays, at half the density.
  if (samples_.size() > kKeptSamples) {
    std::deque<std::array<double, 3>> half;
    for (std::size_t i = 0; i < samples_.size(); i += 2) half.push_back(samples_[i]);
    samples_.swap(half);
  }
  rows_ += static_cast<long>(rows.size());
  t_last_s_ = field(rows.back(), t_col);
  phase_ = field(rows.back(), p_col);
  hub_.publish("samples", nlohmann::json{{"t", t},
                                         {"f", f},
                                         {"r", r},
                                         {"rows", rows_},
                                         {"t_s", num(t_last_s_)},
                                         {"phase", num(phase_)}}
                              .dump());
}

void RunTail::poll_captures() {
  const auto rows = captures_.read_rows();
  const auto col = [&](const char* name) { return captures_.column(name); };
  for (const auto& row : rows) {
    const double true_N = field(row, col("force_true_N"));
    const double measured_N = field(row, col("force_measured_N"));
    const int file_col = col("file"), sensor_col = col("sensor"), step_col = col("step");
    const auto text = [&](int c) {
      return c >= 0 && static_cast<std::size_t>(c) < row.size() ? row[c] : std::string();
    };
    const std::string file = text(file_col);
    // Only a file under captures/ (the run's own naming) becomes a URL.
    const bool safe_file = file.rfind("captures/", 0) == 0 && file.find("..") == std::string::npos;
    const double index = field(row, col("index"));
    nlohmann::json c{{"index", std::isfinite(index) ? nlohmann::json(static_cast<long>(index))
                                                    : nlohmann::json()},
                     {"sensor", text(sensor_col)},
                     {"step", text(step_col)},
                     {"t_s", num(field(row, col("t_s")))},
                     {"force_ref_N", num(field(row, col("force_ref_N")))},
                     {"force_N", num(std::isfinite(true_N) ? true_N : measured_N)},
                     {"force_measured_N", num(measured_N)},
                     {"force_is_true", std::isfinite(true_N)},
                     {"pose",
                      {num(field(row, col("tip_x_m"))), num(field(row, col("tip_y_m"))),
                       num(field(row, col("tip_z_m"))), num(field(row, col("tip_roll_rad"))),
                       num(field(row, col("tip_pitch_rad"))), num(field(row, col("tip_yaw_rad")))}},
                     {"sharpness", num(field(row, col("sharpness")))},
                     {"url", safe_file ? url_prefix_ + file : ""}};
    {
      std::lock_guard<std::mutex> lock(mutex_);
      capture_list_.push_back(c);
      while (capture_list_.size() > kKeptCaptures) capture_list_.pop_front();
    }
    hub_.publish("capture", c.dump());
  }
}

void RunTail::poll_ink() {
  const auto rows = ink_.read_rows();
  if (rows.empty()) return;
  const int s_col = ink_.column("stroke"), x_col = ink_.column("x"), y_col = ink_.column("y");
  const double c = std::cos(paper_.yaw_rad), s = std::sin(paper_.yaw_rad);
  nlohmann::json pts = nlohmann::json::array();
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t i : decimate(rows.size(), 2000)) {
    const double dx = field(rows[i], x_col) - paper_.center_x_m;
    const double dy = field(rows[i], y_col) - paper_.center_y_m;
    // Base frame -> paper frame (the paper's x axis is at yaw from the base's), in mm.
    const std::array<double, 3> p{field(rows[i], s_col), 1e3 * (c * dx + s * dy),
                                  1e3 * (-s * dx + c * dy)};
    if (!std::isfinite(p[0] + p[1] + p[2])) continue;
    ink_points_.push_back(p);
    pts.push_back({p[0], p[1], p[2]});
  }
  while (ink_points_.size() > kKeptInk) ink_points_.pop_front();
  hub_.publish("ink", nlohmann::json{{"points", pts}}.dump());
}

void RunTail::poll_frames() {
  std::error_code ec;
  fs::path newest;
  for (const auto& cam : fs::directory_iterator(dir_ / "frames", ec)) {
    if (!cam.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(cam.path(), ec)) {
      if (f.path().extension() == ".png" && (newest.empty() || f.path() > newest)) {
        newest = f.path();
      }
    }
    break;  // the first camera (the overview, by the scenarios' order)
  }
  if (newest.empty()) return;
  const std::string url = url_prefix_ + fs::relative(newest, dir_, ec).generic_string();
  if (url == last_frame_) return;
  last_frame_ = url;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    frame_url_ = url;
  }
  hub_.publish("frame", nlohmann::json{{"url", url}}.dump());
}

nlohmann::json RunTail::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::json t = nlohmann::json::array(), f = nlohmann::json::array(),
                 r = nlohmann::json::array();
  for (const auto& s : samples_) {
    t.push_back(num(s[0]));
    f.push_back(num(s[1]));
    r.push_back(num(s[2]));
  }
  nlohmann::json ink = nlohmann::json::array();
  for (const auto& p : ink_points_) ink.push_back({p[0], p[1], p[2]});
  nlohmann::json caps = nlohmann::json::array();
  for (const auto& c : capture_list_) caps.push_back(c);
  return {{"samples", {{"t", t}, {"f", f}, {"r", r}}},
          {"rows", rows_},
          {"t_s", num(t_last_s_)},
          {"phase", num(phase_)},
          {"captures", caps},
          {"ink", ink},
          {"frame", frame_url_}};
}

long RunTail::rows_seen() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rows_;
}

}  // namespace testbed::console
