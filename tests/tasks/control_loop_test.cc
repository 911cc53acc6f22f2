// The one control loop on step-on-demand and real-time rigs: the plan sees the measured dt,
// cycles, missed and late states are counted, a silent device trips the watchdog with the log
// kept up to the fault, and every end goes through the rig's safe stop.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hal/mock/mock_backend.h"
#include "hal/mock/streaming_mock.h"
#include "hal/realtime_clock.h"
#include "kinematics/robots.h"
#include "tasks/control_loop.h"

namespace testbed::tasks {
namespace {

namespace fs = std::filesystem;

hal::ArmInfo ur5_info() {
  const auto r = kinematics::ur5_spec();
  return {r.joint_names, r.q_min_rad, r.q_max_rad, r.max_joint_speed_rad_s};
}

// Holds the first state's joints for a number of cycles; logs t and dt.
class HoldPlan : public CyclePlan {
 public:
  explicit HoldPlan(long cycles) : cycles_(cycles) {}
  std::vector<std::string> log_columns() const override { return {"t_s", "dt_s"}; }
  std::optional<RunEnd> begin(hal::Rig&, const hal::ArmState& s, double) override {
    q_ = s.q_rad;
    return std::nullopt;
  }
  CycleStep step(const CycleInput& in) override {
    dts.push_back(in.dt_s);
    CycleStep out;
    out.command = {q_, Eigen::VectorXd::Zero(q_.size())};
    return out;
  }
  void record(const CycleInput& in, const CycleStep&, std::vector<double>& row) override {
    row = {in.t_s, in.dt_s};
  }
  std::optional<RunEnd> on_stop_request(const CycleInput& in) override {
    return RunEnd{RunStatus::interrupted, "stop at " + std::to_string(in.cycle), {}};
  }
  std::optional<RunEnd> after_cycle(const CycleInput& in) override {
    if (in.cycle >= cycles_) return RunEnd{RunStatus::completed, "completed", {}};
    return std::nullopt;
  }
  double expected_end_s() const override { return 0.0; }
  void finish(const RunOutcome& o) override {
    ++finished;
    t_end_s = o.t_end_s;
  }
  std::vector<double> dts;
  int finished = 0;
  double t_end_s = -1.0;

 private:
  long cycles_;
  Eigen::VectorXd q_;
};

SafetyMonitor permissive_safety() {
  scenario::SafetyConfig c;
  c.max_tracking_error_m = 1.0;
  return SafetyMonitor(c, kinematics::ur5_spec(), -1e9, 0.006);
}

Eigen::VectorXd home() {
  Eigen::VectorXd q(6);
  q << 0.0, -1.57, 1.57, -1.57, -1.57, 0.0;
  return q;
}

long lines_in(const fs::path& file) {
  std::ifstream in(file);
  return std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
}

fs::path log_file(const std::string& name) {
  return fs::temp_directory_path() / ("testbed_control_loop_" + name + ".csv");
}

// A generous watchdog (100 ms at 250 Hz): CI machines stall, and only the test of the
// watchdog itself should trip it.
constexpr double kWatchdog_s = 0.1;

struct RealTimeRig {
  std::shared_ptr<hal::PacketSignal> signal = std::make_shared<hal::PacketSignal>();
  std::shared_ptr<hal::mock::StreamingMockArm> arm;
  std::unique_ptr<hal::Rig> rig;
  RealTimeRig(double rate_hz, hal::mock::StreamFaults faults) {
    const auto spec = kinematics::ur5_spec();
    arm = std::make_shared<hal::mock::StreamingMockArm>(
        "arm", ur5_info(), home(), rate_hz, faults, signal,
        [spec](const Eigen::VectorXd& q) { return spec.chain.flange_pose(q); });
    rig = std::make_unique<hal::Rig>(std::make_shared<hal::RealTimeClock>(hal::RealTimeClockOptions{
                                         1.0 / rate_hz, kWatchdog_s, "arm (mock_rt)", signal}),
                                     arm, nullptr);
    rig->set_backend_name("arm", "mock_rt");
  }
};

TEST(ControlLoop, StepOnDemandRigGivesThePeriodAsDtAndCountsEveryCycle) {
  auto m = hal::mock::make_mock_rig(ur5_info(), home(), 0.008);
  m.arm->set_tool_pose_source([spec = kinematics::ur5_spec()](const Eigen::VectorXd& q) {
    return spec.chain.flange_pose(q);
  });
  ControlLoop loop(*m.rig, kinematics::ur5_spec(), Eigen::Isometry3d::Identity(),
                   permissive_safety());
  HoldPlan plan(20);
  RunOptions options;
  options.log_csv = log_file("mock");
  const RunOutcome o = loop.run(plan, options);
  EXPECT_EQ(o.status, RunStatus::completed) << o.message;
  EXPECT_EQ(loop.stats().cycles, 20);
  EXPECT_EQ(loop.stats().missed_cycles, 0);
  EXPECT_FALSE(loop.stats().real_time);
  for (double dt : plan.dts) EXPECT_EQ(dt, 0.008);
  EXPECT_EQ(plan.finished, 1);
  EXPECT_NEAR(plan.t_end_s, 20 * 0.008, 1e-12);
  EXPECT_EQ(lines_in(options.log_csv), 21);
  EXPECT_EQ(m.arm->state(), hal::LifecycleState::inactive);  // the safe stop ran
}

// A real-time clock whose intervals are scripted, not measured: the loop's accounting (missed,
// late and stalled cycles, dt) checked exactly, on any machine. Tick n comes 2 periods after
// the one before when n % 10 == 0 (one state missed) and 4 periods after at n == 55 (a stall:
// three missed); else one period.
class ScriptedRealTimeClock : public hal::Clock {
 public:
  explicit ScriptedRealTimeClock(double period_s) : period_s_(period_s) {}
  hal::Result wait_for_tick() override {
    ++ticks;
    const int periods = ticks == 55 ? 4 : (ticks % 10 == 0 ? 2 : 1);
    dt_s_ = periods * period_s_;
    time_s_ += dt_s_;
    missed_ += periods - 1;
    return hal::Result::ok();
  }
  double time_s() const override { return time_s_; }
  double period_s() const override { return period_s_; }
  double dt_s() const override { return dt_s_; }
  long missed_ticks() const override { return missed_; }
  bool real_time() const override { return true; }
  long ticks = 0;

 private:
  double period_s_, dt_s_ = 0.0, time_s_ = 0.0;
  long missed_ = 0;
};

TEST(ControlLoop, CountsExactlyTheGapsItsClockReports) {
  const double period_s = 0.004;
  auto m = hal::mock::make_mock_rig(ur5_info(), home(), period_s);
  m.arm->set_tool_pose_source([spec = kinematics::ur5_spec()](const Eigen::VectorXd& q) {
    return spec.chain.flange_pose(q);
  });
  auto clock = std::make_shared<ScriptedRealTimeClock>(period_s);
  hal::Rig rig(clock, m.arm, nullptr);
  ControlLoop loop(rig, kinematics::ur5_spec(), Eigen::Isometry3d::Identity(), permissive_safety());
  HoldPlan plan(100);
  RunOptions options;
  options.watchdog_s = 10.0;  // the devices' age is wall time; not under test here
  const RunOutcome o = loop.run(plan, options);
  ASSERT_EQ(o.status, RunStatus::completed) << o.message;
  ASSERT_EQ(clock->ticks, 101);  // the safe stop waits one more tick for its hold (one period)
  const LoopStats& st = loop.stats();
  EXPECT_TRUE(st.real_time);
  EXPECT_EQ(st.cycles, 100);
  // Ticks 10, 20, ..., 100 (one missed each) and 55 (three): 13 missed; 11 intervals over 1.25
  // periods; one over kStallPeriods (3).
  EXPECT_EQ(st.missed_cycles, 13);
  EXPECT_EQ(st.late_cycles, 11);
  EXPECT_EQ(st.stalled_cycles, 1);
  EXPECT_DOUBLE_EQ(st.dt_max_s, 4 * period_s);
  // 89 intervals of one period, 10 of two, one of four: 113 periods over 100 cycles.
  EXPECT_NEAR(st.dt_mean_s, 1.13 * period_s, 1e-15);
  ASSERT_EQ(plan.dts.size(), 100u);
  EXPECT_DOUBLE_EQ(plan.dts[9], 2 * period_s);  // the plan sees the measured dt
  EXPECT_DOUBLE_EQ(plan.dts[54], 4 * period_s);
  EXPECT_NEAR(plan.t_end_s, 113 * period_s, 1e-12);
}

TEST(ControlLoop, RealTimeRigMeasuresDtAndCountsDroppedStates) {
  hal::mock::StreamFaults faults;
  faults.drop_every_n = 10;
  RealTimeRig r(250.0, faults);
  ControlLoop loop(*r.rig, kinematics::ur5_spec(), Eigen::Isometry3d::Identity(),
                   permissive_safety());
  HoldPlan plan(100);
  RunOptions options;
  options.watchdog_s = kWatchdog_s;
  options.log_csv = log_file("rt");
  const RunOutcome o = loop.run(plan, options);
  EXPECT_EQ(o.status, RunStatus::completed) << o.message;
  const LoopStats& st = loop.stats();
  EXPECT_TRUE(st.real_time);
  EXPECT_EQ(st.cycles, 100);
  // 100 states at 250 Hz with one in ten dropped. The mock's thread sends on absolute
  // deadlines, so it sent at least 100 states and dropped one in ten of its periods: at least
  // 11 (packets_dropped counts them). Each drop is a two-period gap, but a gap is measured on
  // the wall clock: a state before it that came late by a quarter period (a loaded CI machine)
  // closes it to under 1.75 periods, and it is not counted. So the exact count is held where
  // time is scripted (CountsExactlyTheGapsItsClockReports) and where packets are sent by hand
  // (tests/hal/realtime_test.cc); here the counts only need to see the drops at all: all 11
  // gaps closed by lateness would take 11 late states in a row of 11 drops.
  EXPECT_GE(r.arm->packets_dropped(), 11);
  EXPECT_GE(st.missed_cycles, 1);
  EXPECT_LE(st.missed_cycles, 60);  // loose: a loaded CI machine stalls the loop too
  EXPECT_GE(st.late_cycles, 1);
  EXPECT_GE(st.dt_max_s, 1.75 * 0.004);  // a gap of two periods was seen as such
  EXPECT_GT(st.dt_mean_s, 0.004);
  EXPECT_EQ(lines_in(options.log_csv), 101);  // the writer thread kept every row
  EXPECT_EQ(st.log_queue.dropped_rows, 0);
}

TEST(ControlLoop, ASilentSensorTripsTheWatchdogAndTheLogIsKept) {
  RealTimeRig r(250.0, {});
  hal::mock::StreamFaults silent;
  silent.silent_after_s = 0.1;
  r.rig->add_force_sensor("plate", std::make_shared<hal::mock::StreamingMockForceSensor>(
                                       "plate", hal::ForceSensorInfo{"plate", 1, 0.0},
                                       Eigen::Vector3d(0, 0, 2.0), 250.0, silent));
  r.rig->set_backend_name("plate", "mock_rt");
  ControlLoop loop(*r.rig, kinematics::ur5_spec(), Eigen::Isometry3d::Identity(),
                   permissive_safety());
  HoldPlan plan(1000);  // 4 s unless stopped
  RunOptions options;
  options.watchdog_s = kWatchdog_s;
  options.log_csv = log_file("watchdog");
  const RunOutcome o = loop.run(plan, options);
  EXPECT_EQ(o.status, RunStatus::hardware_fault);
  EXPECT_NE(o.message.find("watchdog: plate (mock_rt) went quiet"), std::string::npos) << o.message;
  // Stopped soon after the sensor went quiet (0.1 s + 0.1 s), not at the end of the plan.
  EXPECT_LT(o.t_end_s, 1.5);
  const long rows = lines_in(options.log_csv) - 1;
  EXPECT_EQ(rows, loop.stats().cycles - 1);  // every cycle up to the fault (not the fault's)
  EXPECT_GE(rows, 20);
  EXPECT_EQ(r.arm->state(), hal::LifecycleState::inactive);
}

TEST(ControlLoop, StopRequestEndsThroughThePlanAndTheSafeStop) {
  auto m = hal::mock::make_mock_rig(ur5_info(), home(), 0.008);
  m.arm->set_tool_pose_source([spec = kinematics::ur5_spec()](const Eigen::VectorXd& q) {
    return spec.chain.flange_pose(q);
  });
  ControlLoop loop(*m.rig, kinematics::ur5_spec(), Eigen::Isometry3d::Identity(),
                   permissive_safety());
  HoldPlan plan(100);
  std::atomic<bool> stop{true};
  RunOptions options;
  options.stop_requested = &stop;
  const RunOutcome o = loop.run(plan, options);
  EXPECT_EQ(o.status, RunStatus::interrupted);
  EXPECT_EQ(o.message, "stop at 1");
  EXPECT_EQ(m.arm->state(), hal::LifecycleState::inactive);
}

}  // namespace
}  // namespace testbed::tasks
