#pragma once
// A small run folder with known values, written into a fresh temporary directory, so report
// tests run in milliseconds without the simulator.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace testbed::report::testing {

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_file(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

// A temporary folder removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            (std::string("report_test_") + info->test_suite_name() + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct SyntheticRunOptions {
  std::string scenario = "synthetic";
  double rms_mm = 0.25;
  double perimeter_error_mm = 1.5;
  bool with_lines = false;        // adds a "lines" section (only some runs have it)
  bool with_pose_errors = false;  // adds pos_error_mm / rot_error_deg log columns
};

// log.csv: 200 samples over 2 s of a tip drawing a 10 mm circle offset from its reference by
// 0.2 mm in x; ink.csv: one stroke along the circle; metrics.json with known values.
inline void write_synthetic_run(const std::filesystem::path& dir,
                                const SyntheticRunOptions& options = {}) {
  std::string log =
      "t_s,phase,tip_x_m,tip_y_m,tip_z_m,tip_ref_x_m,tip_ref_y_m,tip_ref_z_m,"
      "tool_force_N,pen_down";
  if (options.with_pose_errors) log += ",pos_error_mm,rot_error_deg";
  log += "\n";
  std::string ink = "stroke,t,x,y,z,force\n";
  for (int i = 0; i < 200; ++i) {
    const double t = i * 0.01;
    const double a = t * 3.14159265;
    const double x = 0.4 + 0.005 * std::cos(a);
    const double y = 0.005 * std::sin(a);
    const double force = i < 20 ? 0.0 : 2.0 + 0.1 * std::sin(5 * a);
    log += std::to_string(t) + ",1," + std::to_string(x + 0.0002) + "," + std::to_string(y) +
           ",0.002," + std::to_string(x) + "," + std::to_string(y) + ",0.002," +
           std::to_string(force) + "," + (i < 20 ? "0" : "1");
    if (options.with_pose_errors) {
      log += "," + std::to_string(0.2 + 0.05 * std::sin(a)) + "," +
             std::to_string(0.5 + 0.1 * std::cos(a));
    }
    log += "\n";
    if (i >= 20) {
      ink += "0," + std::to_string(t) + "," + std::to_string(x + 0.0002) + "," + std::to_string(y) +
             ",0.002," + std::to_string(force) + "\n";
    }
  }
  write_file(dir / "log.csv", log);
  write_file(dir / "ink.csv", ink);
  std::string metrics = R"({
  "scenario": ")" + options.scenario +
                        R"(",
  "seed": 7,
  "outcome": {"status": "completed", "message": "completed <ok>", "t_end_s": 2.0},
  "tracking": {"draw_tip_error_rms_mm": )" +
                        std::to_string(options.rms_mm) +
                        R"(, "draw_tip_error_max_mm": 0.75, "draw_samples": 180},
  "force": {"tool_force_mean_drawing_N": 2.125, "tool_force_max_N": 2.5},
  "square": {"perimeter_error_mm": )" +
                        std::to_string(options.perimeter_error_mm) +
                        R"(, "side_x_mm": 49.5},
  "run": {"phases": [{"name": "draw", "t_start_s": 0.0, "t_end_s": 2.0}]})";
  if (options.with_lines)
    metrics += R"(,
  "lines": {"straightness_max_mm": 0.375, "count": 4})";
  metrics += "\n}\n";
  write_file(dir / "metrics.json", metrics);
}

}  // namespace testbed::report::testing
