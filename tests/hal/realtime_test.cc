// The HAL on a real-time clock: packet-paced ticks, missed-packet accounting, the watchdog, the
// latest-value hand-over, and the rig's lifecycle when a device fails or goes quiet. Timing is
// never asserted tightly (CI shares a noisy machine): counts have lower bounds that hold on any
// machine (packets sent by hand, gaps made by sleeps that never end early) and loose upper ones.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "hal/latest_value.h"
#include "hal/mock/mock_backend.h"
#include "hal/mock/streaming_mock.h"
#include "hal/realtime_clock.h"
#include "kinematics/robots.h"

namespace testbed::hal {
namespace {

using SteadyClock = std::chrono::steady_clock;

ArmInfo ur5_info() {
  const auto r = kinematics::ur5_spec();
  return {r.joint_names, r.q_min_rad, r.q_max_rad, r.max_joint_speed_rad_s};
}

struct StreamingRig {
  std::shared_ptr<PacketSignal> signal = std::make_shared<PacketSignal>();
  std::shared_ptr<mock::StreamingMockArm> arm;
  std::shared_ptr<RealTimeClock> clock;
  StreamingRig(double rate_hz, mock::StreamFaults faults, int watchdog_periods = 3) {
    // The clock takes a time: a multiple of the period here, as control.watchdog_periods gives.
    arm = std::make_shared<mock::StreamingMockArm>("arm", ur5_info(), Eigen::VectorXd::Zero(6),
                                                   rate_hz, faults, signal);
    clock = std::make_shared<RealTimeClock>(
        RealTimeClockOptions{1.0 / rate_hz, watchdog_periods / rate_hz, "arm (mock_rt)", signal});
  }
};

TEST(LatestValue, HandsOverTheNewestValueWithItsSequence) {
  LatestValue<int> slot;
  int v = -1;
  EXPECT_EQ(slot.load(v), 0u);
  EXPECT_EQ(v, -1);  // nothing stored: untouched
  slot.store(3);
  slot.store(7);
  EXPECT_EQ(slot.load(v), 2u);
  EXPECT_EQ(v, 7);
  EXPECT_LT(slot.age_s(), 1.0);
}

TEST(RealTimeClock, TicksOnPacketsAndCountsEveryDroppedOne) {
  mock::StreamFaults faults;
  faults.drop_every_n = 5;            // 20 % of the packets never arrive
  StreamingRig r(200.0, faults, 40);  // a generous watchdog: CI machines stall
  ASSERT_TRUE(r.arm->configure());
  const long dropped_before = r.arm->packets_dropped();
  int ticks = 0;
  for (; ticks < 100; ++ticks) ASSERT_TRUE(r.clock->wait_for_tick()) << ticks;
  const long dropped = r.arm->packets_dropped() - dropped_before;
  EXPECT_GE(dropped, 19);
  // Every drop is a gap of two periods, but measured on the wall clock: the mock sends on
  // absolute deadlines, so a state before a drop that came a quarter period late (a loaded
  // machine) closes the gap below the 1.75 periods counted as a miss. The count per gap is held
  // where the packets are sent by hand (CountsAtLeastEveryGapAndEveryOvertakenPacket); here the
  // drops need only be seen.
  EXPECT_GE(r.clock->missed_ticks(), 1);
  EXPECT_LE(r.clock->missed_ticks(), dropped + 50);  // scheduling noise may add late ones
  EXPECT_GT(r.clock->dt_s(), 0.0);
  EXPECT_GT(r.clock->time_s(), 0.4);  // 100 states at 200 Hz with 20 % lost: > 0.5 s
  ASSERT_TRUE(r.arm->cleanup());
}

// The same accounting with the packets sent by hand from this thread, so each count has a bound
// that holds on any machine. A "drop" is two periods of sleep before the next packet: sleep_for
// never returns early and the tick is stamped after the packet, so the gap the clock sees is at
// least two periods and it counts at least one missed (floor(2 + 0.25) - 1 = 1). Two packets
// before one wait are one overtaken, counted as such whatever the gap. Upper bound: a stall
// adds missed ticks, never more than the run's length in periods.
TEST(RealTimeClock, CountsAtLeastEveryGapAndEveryOvertakenPacket) {
  const double period_s = 0.004;
  auto signal = std::make_shared<PacketSignal>();
  RealTimeClock clock(RealTimeClockOptions{period_s, 1.0, "hand", signal});
  const auto sleep_periods = [&](int n) {
    std::this_thread::sleep_for(std::chrono::duration<double>(n * period_s));
  };
  signal->notify();
  ASSERT_TRUE(clock.wait_for_tick());  // the first tick: no gap measured yet
  const auto start = SteadyClock::now();
  int gaps = 0, overtaken = 0;
  for (int k = 1; k <= 60; ++k) {
    if (k % 10 == 0) {
      sleep_periods(2);  // the packet of the period between never came
      ++gaps;
    } else {
      sleep_periods(1);
    }
    signal->notify();
    if (k % 15 == 0) {
      signal->notify();  // two states arrived before the loop looked: the older is overtaken
      ++overtaken;
    }
    ASSERT_TRUE(clock.wait_for_tick()) << k;
  }
  const double elapsed_periods =
      std::chrono::duration<double>(SteadyClock::now() - start).count() / period_s;
  ASSERT_EQ(gaps, 6);
  ASSERT_EQ(overtaken, 4);
  // A gap and an overtaken packet in the same interval count once (the larger): k = 30 and 60.
  EXPECT_GE(clock.missed_ticks(), gaps + overtaken - 2);
  EXPECT_LE(clock.missed_ticks(), static_cast<long>(elapsed_periods) + overtaken);
}

TEST(RealTimeClock, WatchdogNamesTheSilentSourceAfterItsLimit) {
  mock::StreamFaults faults;
  faults.silent_after_s = 0.05;
  StreamingRig r(200.0, faults, 3);
  ASSERT_TRUE(r.arm->configure());
  Result last;
  SteadyClock::time_point last_ok = SteadyClock::now();
  for (int i = 0; i < 1000; ++i) {
    last = r.clock->wait_for_tick();
    if (!last) break;
    last_ok = SteadyClock::now();
  }
  ASSERT_FALSE(last);
  const double waited_s = std::chrono::duration<double>(SteadyClock::now() - last_ok).count();
  EXPECT_EQ(last.kind, ErrorKind::connection);
  EXPECT_NE(last.message.find(
                "arm (mock_rt) went quiet: no state for 15.0 ms (3.0 control periods of 5.0 ms)"),
            std::string::npos)
      << last.message;
  EXPECT_GE(waited_s, 0.015 * 0.9);  // it waited its limit ...
  EXPECT_LT(waited_s, 1.0);          // ... and did not hang
}

TEST(RealTimeClock, TimerPacesWithoutAStream) {
  RealTimeClock clock({0.002, 3, "timer", nullptr});
  EXPECT_TRUE(clock.real_time());
  const auto start = SteadyClock::now();
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(clock.wait_for_tick());
  const double elapsed_s = std::chrono::duration<double>(SteadyClock::now() - start).count();
  EXPECT_GE(elapsed_s, 50 * 0.002 * 0.95);  // deadlines are absolute: never early
  EXPECT_NEAR(clock.time_s(), elapsed_s, 0.05);
}

TEST(RealTimeClock, RejectsAPeriodOrWatchdogThatCannotWork) {
  EXPECT_THROW(RealTimeClock({0.0, 3, "x", nullptr}), std::invalid_argument);
  EXPECT_THROW(RealTimeClock({0.01, 0, "x", nullptr}), std::invalid_argument);
}

// A sensor whose link cannot be opened.
class UnpluggedSensor : public ForceSensor {
 public:
  using ForceSensor::ForceSensor;
  const ForceSensorInfo& info() const override { return info_; }
  Result read(ForceReading&) override { return Result::ok(); }

 private:
  Result on_configure() override {
    return Result::error(ErrorKind::connection, "/dev/ttyACM0: no such device");
  }
  ForceSensorInfo info_;
};

TEST(RigLifecycle, AFailedConfigureUndoesWhatStartDid) {
  auto m = mock::make_mock_rig(ur5_info(), Eigen::VectorXd::Zero(6), 0.008);
  m.rig->add_force_sensor("plate", std::make_shared<UnpluggedSensor>("plate"));
  m.rig->set_backend_name("plate", "serial");
  const Result r = m.rig->start();
  ASSERT_FALSE(r);
  EXPECT_EQ(r.kind, ErrorKind::connection);
  EXPECT_NE(r.message.find("plate (serial): configure failed: /dev/ttyACM0: no such device"),
            std::string::npos)
      << r.message;
  // Nothing is left up: the arm and the tool sensor configured before it are cleaned up.
  EXPECT_EQ(m.arm->state(), LifecycleState::unconfigured);
  EXPECT_EQ(m.tool_force->state(), LifecycleState::unconfigured);
}

TEST(RigLifecycle, StopOnASilentLinkGivesUpInBoundedTime) {
  mock::StreamFaults faults;
  faults.silent_after_s = 0.03;
  StreamingRig r(200.0, faults, 3);
  Rig rig(r.clock, r.arm, nullptr);
  ASSERT_TRUE(rig.start());
  Result tick;  // the loop runs until the watchdog says the link is dead
  for (int i = 0; i < 1000 && (tick = r.clock->wait_for_tick()); ++i) {
  }
  ASSERT_EQ(tick.kind, ErrorKind::connection);
  const auto start = SteadyClock::now();
  const Result stopped = rig.stop();
  const double took_s = std::chrono::duration<double>(SteadyClock::now() - start).count();
  ASSERT_FALSE(stopped);
  EXPECT_NE(stopped.message.find("the hold command was not confirmed: watchdog"), std::string::npos)
      << stopped.message;
  EXPECT_LT(took_s, 1.0);
  EXPECT_EQ(r.arm->state(), LifecycleState::inactive);  // deactivated all the same
  EXPECT_GT(r.arm->seconds_since_update(), 0.015);      // silent for at least the watchdog limit
}

TEST(StreamingMock, ArmFollowsItsCommandsOnePacketLater) {
  StreamingRig r(500.0, {}, 100);
  Rig rig(r.clock, r.arm, nullptr);
  ASSERT_TRUE(rig.start());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[0] = 0.001;
  ASSERT_TRUE(r.arm->write({q, Eigen::VectorXd::Zero(6)}));
  ArmState s;
  const long missed_before = r.clock->missed_ticks();
  int packets = 0;
  for (; packets < 100; ++packets) {
    ASSERT_TRUE(r.clock->wait_for_tick());
    ASSERT_TRUE(r.arm->read(s));
    if (s.q_rad[0] == 0.001) break;
  }
  EXPECT_LE(packets, 2);  // the next packet (or the one after, if one was in flight)
  EXPECT_DOUBLE_EQ(s.q_rad[0], 0.001);
  // The packet that applied the command says the arm moved 1 mrad in one period. The reader
  // sees only the newest packet: if a packet was overtaken (the test thread was late), the one
  // it sees may be the next, with the arm at rest.
  if (r.clock->missed_ticks() == missed_before) {
    EXPECT_NEAR(s.qd_rad_s[0], 0.001 * 500.0, 1e-9);
  } else {
    EXPECT_TRUE(std::abs(s.qd_rad_s[0] - 0.5) < 1e-9 || s.qd_rad_s[0] == 0.0) << s.qd_rad_s[0];
  }
  // A target beyond the speed limit faults the arm, as on a real controller.
  q[0] = 1.0;
  EXPECT_EQ(r.arm->write({q, Eigen::VectorXd::Zero(6)}).kind, ErrorKind::bad_command);
  EXPECT_EQ(r.arm->state(), LifecycleState::fault);
  rig.stop();
}

}  // namespace
}  // namespace testbed::hal
