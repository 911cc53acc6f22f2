// The real-time loop's timing on this machine: tasks::ControlLoop on a rig paced by a streaming
// arm (backend mock_rt: its own thread sends a state every period, as a UR controller does over
// RTDE at 125 Hz (CB3) or 500 Hz (e-Series)), with the log on the writer thread. Prints, per
// rate: the deviation of each cycle's period from nominal (mean, p50, p99, max), missed and late
// cycles, and the loop's compute time per cycle. A timed run, not a Google Benchmark: what it
// measures is the wall clock. Usage: realtime_loop_bench [seconds per rate, default 10]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "analysis/statistics.h"
#include "bench/hold_plan.h"
#include "bench/summary_json.h"
#include "hal/mock/streaming_mock.h"
#include "hal/realtime_clock.h"
#include "kinematics/robots.h"
#include "tasks/control_loop.h"

namespace {

using namespace testbed;

// Far above any stall: the bench measures the gaps (docs/safety.md's table of the default's
// choice), it must not stop at one.
constexpr double kWatchdog_s = 1.0;

void measure(double rate_hz, double seconds, std::map<std::string, double>& figures) {
  const auto spec = kinematics::ur5_spec();
  Eigen::VectorXd home(6);
  home << 0.0, -1.57, 1.57, -1.57, -1.57, 0.0;
  auto signal = std::make_shared<hal::PacketSignal>();
  auto arm = std::make_shared<hal::mock::StreamingMockArm>(
      "arm",
      hal::ArmInfo{spec.joint_names, spec.q_min_rad, spec.q_max_rad, spec.max_joint_speed_rad_s},
      home, rate_hz, hal::mock::StreamFaults{}, signal,
      [spec](const Eigen::VectorXd& q) { return spec.chain.flange_pose(q); });
  hal::Rig rig(std::make_shared<hal::RealTimeClock>(
                   hal::RealTimeClockOptions{1.0 / rate_hz, kWatchdog_s, "arm (mock_rt)", signal}),
               arm, nullptr);
  scenario::SafetyConfig safety_config;
  safety_config.max_tracking_error_m = 1.0;
  tasks::ControlLoop loop(rig, spec, Eigen::Isometry3d::Identity(),
                          tasks::SafetyMonitor(safety_config, spec, -1e9, 0.006));
  bench::HoldPlan plan(static_cast<long>(seconds * rate_hz));
  tasks::RunOptions options;
  options.log_csv = std::filesystem::temp_directory_path() / "testbed_realtime_bench.csv";
  options.watchdog_s = kWatchdog_s;
  const tasks::RunOutcome outcome = loop.run(plan, options);
  std::filesystem::remove(options.log_csv);
  if (outcome.status != tasks::RunStatus::completed) {
    std::printf("%.0f Hz: %s\n", rate_hz, outcome.message.c_str());
    return;
  }
  const double period = 1.0 / rate_hz;
  std::vector<double> deviation_ms;
  for (double dt : plan.dts) deviation_ms.push_back(std::abs(dt - period) * 1e3);
  const tasks::LoopStats& st = loop.stats();
  const std::string key = std::to_string(static_cast<int>(rate_hz)) + "hz_";
  figures[key + "deviation_p50_ms"] = analysis::percentile(deviation_ms, 0.5);
  figures[key + "deviation_p99_ms"] = analysis::percentile(deviation_ms, 0.99);
  figures[key + "deviation_max_ms"] = *std::max_element(deviation_ms.begin(), deviation_ms.end());
  figures[key + "missed_cycles"] = static_cast<double>(st.missed_cycles);
  figures[key + "cycles"] = static_cast<double>(st.cycles);
  std::printf(
      "%5.0f Hz  %6ld cycles  |dt - period| ms: mean %.4f p50 %.4f p99 %.4f max %.4f  missed %ld  "
      "late %ld  compute p99 %.1f us  log rows dropped %ld  SCHED_FIFO %s\n",
      rate_hz, st.cycles, analysis::mean(deviation_ms), analysis::percentile(deviation_ms, 0.5),
      analysis::percentile(deviation_ms, 0.99),
      *std::max_element(deviation_ms.begin(), deviation_ms.end()), st.missed_cycles, st.late_cycles,
      st.compute_p99_s * 1e6, st.log_queue.dropped_rows, st.realtime_priority ? "yes" : "no");
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  std::printf("real-time control loop against a streaming arm (mock_rt), %.0f s per rate\n",
              seconds);
  std::map<std::string, double> figures;
  for (double rate_hz : {125.0, 500.0}) measure(rate_hz, seconds, figures);
  testbed::bench::write_summary_json(figures);
  return 0;
}
